// The allocation with the schedule: greedy, brute force and the MILP on random
// instances, and the properties that tie them (optimal <= greedy, the bound
// below every schedule, brute force = MILP on small instances).

#include "optimize/milp_schedule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace hemuro;
using planning::ScheduleProblem;

namespace {

// Robots of a few kinds; some missions only some kinds can do; durations vary by robot.
ScheduleProblem random_problem(std::size_t robots, std::size_t missions, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> length(10.0, 120.0), speed(0.6, 1.6), unit(0.0, 1.0);
  ScheduleProblem p;
  std::vector<double> pace;
  for (std::size_t r = 0; r < robots; ++r) {
    p.robots.push_back("R" + std::to_string(r));
    pace.push_back(speed(rng));
  }
  p.duration.assign(robots, std::vector<double>(missions, 0.0));
  for (std::size_t m = 0; m < missions; ++m) {
    p.missions.push_back("M" + std::to_string(m));
    const double work = length(rng);
    const bool special = unit(rng) < 0.3;  // only robot 0 (and 1 when there are 3+) can do it
    for (std::size_t r = 0; r < robots; ++r)
      p.duration[r][m] = special && r > (robots > 2 ? 1u : 0u) ? -1.0 : work * pace[r];
  }
  return p;
}

// Robots and missions in a plane: a mission is a trip from its first goal to its end; approaches
// are straight lines at the robot's speed; some robots drain and must charge.
ScheduleProblem random_routed_problem(std::size_t robots, std::size_t missions, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coord(0.0, 40.0), speed(0.3, 1.0), unit(0.0, 1.0);
  struct Point { double x, y; };
  auto far = [](Point a, Point b) { return std::hypot(a.x - b.x, a.y - b.y); };
  std::vector<Point> first(missions), end(missions);
  std::vector<bool> special(missions);
  for (std::size_t m = 0; m < missions; ++m) {
    first[m] = {coord(rng), coord(rng)}, end[m] = {coord(rng), coord(rng)};
    special[m] = unit(rng) < 0.3;
  }
  ScheduleProblem p;
  p.duration.assign(robots, std::vector<double>(missions, -1.0));
  p.routing.resize(robots);
  for (std::size_t r = 0; r < robots; ++r) {
    p.robots.push_back("R" + std::to_string(r));
    const double v = speed(rng);
    const Point at{coord(rng), coord(rng)};
    auto& route = p.routing[r];
    route.work.assign(missions, -1.0);
    route.work_drain.assign(missions, 0.0);
    route.from_start.assign(missions, planning::kNoSchedule);
    route.after.assign(missions, std::vector<double>(missions, planning::kNoSchedule));
    route.drain_per_approach_s = 0.2;
    if (r % 2 == 0) route.drain_allowance = 20.0, route.charge_rate = 2.0, route.station_detour = 5.0 + 10.0 * unit(rng);
    if (r == 0 && seed % 3 == 0) route.before_last_allowance = 8.0;
    for (std::size_t m = 0; m < missions; ++m) {
      if (special[m] && r > 0) continue;  // only robot 0
      route.work[m] = far(first[m], end[m]) / v + 2.0;
      route.work_drain[m] = 1.0 + 0.2 * far(first[m], end[m]) / v;
      route.from_start[m] = far(at, first[m]) / v;
    }
    for (std::size_t m = 0; m < missions; ++m) {
      if (route.work[m] < 0) continue;
      double cheapest = route.from_start[m];
      for (std::size_t from = 0; from < missions; ++from)
        if (from != m && route.work[from] >= 0)
          cheapest = std::min(cheapest, route.after[from][m] = far(end[from], first[m]) / v);
      p.duration[r][m] = route.work[m] + cheapest;
    }
    route.sure_drain.assign(missions, 0.0);
    for (std::size_t m = 0; m < missions; ++m)
      if (route.work[m] >= 0) route.sure_drain[m] = route.work_drain[m] + 0.2 * (p.duration[r][m] - route.work[m]);
  }
  for (std::size_t m = 0; m < missions; ++m) p.missions.push_back("M" + std::to_string(m));
  return p;
}

// The MILP proves the brute force optimum, its schedule's makespan is what it says, and optimal <= greedy.
planning::SolvedSchedule expect_brute_force_optimum(const planning::ScheduleSolver& milp, const ScheduleProblem& p,
                                                    std::uint64_t seed) {
  const auto brute = planning::brute_force_schedule(p);
  const auto solved = milp.solve(p, 10.0);
  EXPECT_TRUE(solved.optimal) << "seed " << seed;
  EXPECT_NEAR(solved.best.makespan, brute.makespan, 1e-6) << "seed " << seed;
  EXPECT_NEAR(planning::makespan(p, solved.best.robot_of), solved.best.makespan, 1e-9);
  EXPECT_LE(solved.lower_bound, solved.best.makespan + 1e-9);
  EXPECT_GE(solved.lower_bound, solved.best.makespan * (1.0 - 1e-5));
  EXPECT_LE(solved.best.makespan, planning::greedy_schedule(p).makespan + 1e-9) << "optimal <= greedy, seed " << seed;
  return solved;
}

ScheduleProblem assignment_form(ScheduleProblem p) {
  p.routing.clear();
  return p;
}

} // namespace

TEST(Schedule, MakespanIsTheLongestRobotsLoadAndRefusesWhatARobotCannotDo) {
  ScheduleProblem p{{"A", "B"}, {"M1", "M2", "M3"}, {{10, 20, -1}, {5, 5, 30}}, {}};
  EXPECT_DOUBLE_EQ(planning::makespan(p, {0, 0, 1}), 30.0);
  EXPECT_DOUBLE_EQ(planning::makespan(p, {1, 1, 1}), 40.0);
  EXPECT_EQ(planning::makespan(p, {0, 0, 0}), planning::kNoSchedule) << "A cannot do M3";
  EXPECT_EQ(planning::makespan(p, {0, -1, 1}), planning::kNoSchedule) << "M2 has nobody";
  EXPECT_DOUBLE_EQ(planning::brute_force_schedule(p).makespan, 30.0);
  EXPECT_DOUBLE_EQ(planning::simple_lower_bound(p), 30.0) << "M3 alone takes 30 s";
}

TEST(Schedule, BruteForceNeverLosesToGreedyAndTheBoundIsBelowBoth) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const auto p = random_problem(3, 7, seed);
    const auto brute = planning::brute_force_schedule(p);
    const auto greedy = planning::greedy_schedule(p);
    EXPECT_LE(brute.makespan, greedy.makespan + 1e-9) << "seed " << seed;
    EXPECT_LE(planning::simple_lower_bound(p), brute.makespan + 1e-9) << "seed " << seed;
    EXPECT_DOUBLE_EQ(planning::makespan(p, greedy.robot_of), greedy.makespan);
  }
}

TEST(Schedule, TheMilpFindsTheBruteForceOptimumOnSmallInstances) {
  const auto milp = optimize::make_milp_solver();
  int greedy_beaten = 0;
  for (std::uint64_t seed = 1; seed <= 25; ++seed) {
    const auto p = random_problem(seed % 2 ? 3 : 2, 7, seed);
    const auto solved = expect_brute_force_optimum(*milp, p, seed);
    greedy_beaten += solved.best.makespan < planning::greedy_schedule(p).makespan - 1e-6;
  }
  EXPECT_GT(greedy_beaten, 0) << "instances where greedy is not optimal: the test can tell them apart";
}

TEST(Schedule, ATimeLimitGivesTheBestScheduleFoundAndAProvenBound) {
  const auto p = random_problem(6, 60, 99);
  const auto solved = optimize::make_milp_solver()->solve(p, 0.2);
  EXPECT_LE(solved.best.makespan, planning::greedy_schedule(p).makespan + 1e-9);
  EXPECT_LE(solved.lower_bound, solved.best.makespan + 1e-9);
  EXPECT_GE(solved.lower_bound, planning::simple_lower_bound(p) - 1e-9);
  EXPECT_NEAR(planning::makespan(p, solved.best.robot_of), solved.best.makespan, 1e-9);
}

TEST(Schedule, AMissionNobodyCanDoHasNoSchedule) {
  ScheduleProblem p{{"A"}, {"M1"}, {{-1}}, {}};
  const auto solved = optimize::make_milp_solver()->solve(p, 1.0);
  EXPECT_EQ(solved.best.makespan, planning::kNoSchedule);
  EXPECT_FALSE(solved.optimal);
}

TEST(RoutedSchedule, ARobotsLoadIsItsWorkItsCheapestApproachesEachUsedOnceAndTheChargingTheyForce) {
  ScheduleProblem p{{"A"}, {"M1", "M2"}, {{13, 13}}, {}};
  planning::RobotRouting route;
  route.work = {10, 10};
  route.from_start = {5, 100};
  route.after = {{-1, 3}, {50, -1}};  // M1's end is 3 s from M2, M2's end 50 s from M1
  route.work_drain = {4, 4};
  route.drain_per_approach_s = 1.0;
  p.routing = {route};
  std::vector<int> pred;
  EXPECT_DOUBLE_EQ(planning::robot_load(p, 0, {0, 1}, &pred), 10 + 10 + 5 + 3) << "start -> M1 -> M2";
  EXPECT_EQ(pred, (std::vector<int>{-1, 0}));
  EXPECT_DOUBLE_EQ(planning::robot_load(p, 0, {1}), 10 + 100) << "alone, M2 is reached from the start";
  EXPECT_DOUBLE_EQ(planning::makespan(p, {0, 0}), 28.0);
  p.routing[0].drain_allowance = 10.0;  // drains 4 + 4 + 5 + 3 = 16: 6 % beyond the allowance
  p.routing[0].charge_rate = 2.0;
  EXPECT_EQ(planning::makespan(p, {0, 0}), planning::kNoSchedule) << "no spot to charge at";
  p.routing[0].station_detour = 7.0;
  EXPECT_DOUBLE_EQ(planning::makespan(p, {0, 0}), 28.0 + 3.0 + 7.0) << "the charge and the visit to a spot";
  p.routing[0].charge_rate = 0.0;
  EXPECT_EQ(planning::makespan(p, {0, 0}), planning::kNoSchedule) << "it cannot charge";
  // Starting every mission above a level: before its last mission the robot drained at least
  // 9 + 7 (the missions' sure drains) less the largest sure drain of any mission it can do (9).
  p.routing[0].drain_allowance = planning::kNoSchedule;
  p.routing[0].charge_rate = 2.0;
  p.routing[0].sure_drain = {9, 7};
  p.routing[0].before_last_allowance = 5.0;
  EXPECT_DOUBLE_EQ(planning::makespan(p, {0, 0}), 28.0 + (7.0 - 5.0) / 2.0 + 7.0);
  p.routing[0].before_last_allowance = 7.0;
  EXPECT_DOUBLE_EQ(planning::makespan(p, {0, 0}), 28.0) << "7 % before the last mission is allowed";
}

TEST(RoutedSchedule, TheMilpFindsTheBruteForceOptimumAndItBoundsTheAssignmentFormFromAbove) {
  const auto milp = optimize::make_milp_solver();
  int tighter = 0, charged = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto p = random_routed_problem(seed % 2 ? 3 : 2, 6, seed);
    const auto brute = planning::brute_force_schedule(p);
    expect_brute_force_optimum(*milp, p, seed);
    EXPECT_LE(planning::simple_lower_bound(p), brute.makespan + 1e-9) << "seed " << seed;
    const double loose = planning::brute_force_schedule(assignment_form(p)).makespan;
    EXPECT_LE(loose, brute.makespan + 1e-9) << "each duration counts the cheapest approach, seed " << seed;
    tighter += brute.makespan > loose + 1e-6;
    for (std::size_t r = 0; r < p.robots.size(); r += 2) {
      std::vector<std::size_t> mine;
      for (std::size_t m = 0; m < p.missions.size(); ++m)
        if (brute.robot_of[m] == static_cast<int>(r)) mine.push_back(m);
      auto without = p;
      without.routing[r].drain_allowance = planning::kNoSchedule;
      charged += planning::robot_load(p, r, mine) > planning::robot_load(without, r, mine) + 1e-9;
    }
  }
  EXPECT_GT(tighter, 10) << "the routed form is tighter on most instances";
  EXPECT_GT(charged, 0) << "instances where charging counts: the test can tell";
}

TEST(RoutedSchedule, ATimeLimitGivesAProvenBoundBetweenTheSimpleOneAndTheBestSchedule) {
  const auto p = random_routed_problem(4, 24, 7);
  const auto solved = optimize::make_milp_solver()->solve(p, 0.5);
  EXPECT_LE(solved.best.makespan, planning::greedy_schedule(p).makespan + 1e-9);
  EXPECT_LE(solved.lower_bound, solved.best.makespan + 1e-9);
  EXPECT_GT(solved.lower_bound, planning::simple_lower_bound(p) + 1e-6) << "the approaches and charging count";
  EXPECT_NEAR(planning::makespan(p, solved.best.robot_of), solved.best.makespan, 1e-9);
}
