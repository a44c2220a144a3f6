// The allocation with the schedule: greedy, brute force and the MILP on random
// instances, and the properties that tie them (optimal <= greedy, the bound
// below every schedule, brute force = MILP on small instances).

#include "optimize/milp_schedule.hpp"

#include <gtest/gtest.h>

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

} // namespace

TEST(Schedule, MakespanIsTheLongestRobotsLoadAndRefusesWhatARobotCannotDo) {
  ScheduleProblem p{{"A", "B"}, {"M1", "M2", "M3"}, {{10, 20, -1}, {5, 5, 30}}};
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
    const auto brute = planning::brute_force_schedule(p);
    const auto solved = milp->solve(p, 10.0);
    ASSERT_TRUE(solved.optimal) << "seed " << seed;
    EXPECT_NEAR(solved.best.makespan, brute.makespan, 1e-6) << "seed " << seed;
    EXPECT_NEAR(planning::makespan(p, solved.best.robot_of), solved.best.makespan, 1e-9);
    EXPECT_LE(solved.lower_bound, solved.best.makespan + 1e-9);
    EXPECT_GE(solved.lower_bound, solved.best.makespan * (1.0 - 1e-5));
    const double greedy = planning::greedy_schedule(p).makespan;
    EXPECT_LE(solved.best.makespan, greedy + 1e-9) << "optimal <= greedy, seed " << seed;
    greedy_beaten += solved.best.makespan < greedy - 1e-6;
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
  ScheduleProblem p{{"A"}, {"M1"}, {{-1}}};
  const auto solved = optimize::make_milp_solver()->solve(p, 1.0);
  EXPECT_EQ(solved.best.makespan, planning::kNoSchedule);
  EXPECT_FALSE(solved.optimal);
}
