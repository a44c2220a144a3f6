// What history.jsonl keeps (history/thinning.hpp): a robot's samples along its way within the rule's
// errors, the last of a burst of replans, a mission's first and last auction rounds; everything else
// as it was, and a thinned history thins to itself.

#include "history/thinning.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

using namespace hemuro::history;

namespace {

Event sample(double t, const std::string& robot, double x, double y, double battery) {
  Event e;
  e.time = t;
  e.kind = Kind::robot_sample;
  e.robot = robot;
  e.position = {x, y, 0};
  e.battery = battery;
  return e;
}

Event of(double t, Kind kind, const std::string& mission, std::uint32_t auction, const std::string& robot = "") {
  Event e;
  e.time = t;
  e.kind = kind;
  e.mission = mission;
  e.auction = auction;
  e.robot = robot;
  e.owner = "CS1";
  return e;
}

std::size_t count(const History& h, Kind k) {
  return static_cast<std::size_t>(std::count_if(h.begin(), h.end(), [k](const Event& e) { return e.kind == k; }));
}

// The robot's position at time t, read off the kept samples as the dashboard and the map draw them.
std::pair<double, double> drawn_at(const History& h, const std::string& robot, double t) {
  const Event* before = nullptr;
  for (const auto& e : h) {
    if (e.kind != Kind::robot_sample || e.robot != robot) continue;
    if (e.time <= t) before = &e;
    else if (before) {
      const double r = (t - before->time) / (e.time - before->time);
      return {before->position.x + r * (e.position.x - before->position.x), before->position.y + r * (e.position.y - before->position.y)};
    }
  }
  return {before->position.x, before->position.y};
}

} // namespace

TEST(Thinning, SamplesAlongAWayKeepItsCornersAndTheBatterysWithinTheErrors) {
  History h;
  h.push_back(of(0, Kind::execution_began, "M1", 1, "R1"));
  // 100 s east at 0.1 m/s, then 100 s north: one corner; the battery falls evenly, then drops by 5 % at once.
  for (int t = 0; t <= 200; ++t) {
    const double x = t <= 100 ? 0.1 * t : 10.0, y = t <= 100 ? 0.0 : 0.1 * (t - 100);
    h.push_back(sample(t, "R1", x, y, 100.0 - 0.05 * t - (t >= 150 ? 5.0 : 0.0)));
  }
  h.push_back(of(200, Kind::execution_ended, "M1", 1, "R1"));
  ThinningCounts c;
  const History t = thin(h, {}, &c);
  EXPECT_LT(count(t, Kind::robot_sample), 10u) << "a straight, even way needs few";
  EXPECT_EQ(c.samples_dropped, count(h, Kind::robot_sample) - count(t, Kind::robot_sample));
  for (double at : {0.0, 37.5, 99.0, 100.0, 101.0, 163.2, 200.0}) {
    const auto [x, y] = drawn_at(t, "R1", at);
    const auto [tx, ty] = drawn_at(h, "R1", at);
    EXPECT_LE(std::hypot(x - tx, y - ty), ThinningRule{}.sample_error_m + 1e-9) << "at " << at << " s";
  }
  auto has = [&](double time) {
    return std::any_of(t.begin(), t.end(), [&](const Event& e) { return e.kind == Kind::robot_sample && e.time == time; });
  };
  EXPECT_TRUE(has(0) && has(200)) << "a run's first and last";
  EXPECT_TRUE(has(100)) << "the corner";
  EXPECT_TRUE(has(149) && has(150)) << "either side of the battery's step";
  EXPECT_EQ(thin(t), t) << "thinning a thinned history changes nothing";
}

TEST(Thinning, AnotherEventOfTheRobotEndsARunAndKeepsTheSamplesAroundIt) {
  History h;
  for (int t = 0; t <= 10; ++t) h.push_back(sample(t, "R1", 0.1 * t, 0, 90));
  h.push_back(of(5.5, Kind::robot_status, "", 0, "R1"));
  for (int t = 11; t <= 20; ++t) h.push_back(sample(t, "R1", 0.1 * t, 0, 90));
  h.push_back(sample(21, "R2", 5, 5, 150));  // out of range: always kept
  const History t = thin(h);
  std::vector<double> kept;
  for (const auto& e : t)
    if (e.kind == Kind::robot_sample && e.robot == "R1") kept.push_back(e.time);
  EXPECT_EQ(kept, (std::vector<double>{0, 10, 11, 20}));
  EXPECT_EQ(count(t, Kind::robot_status), 1u);
  EXPECT_EQ(t.back().battery, 150.0);
}

TEST(Thinning, ABurstOfReplansKeepsItsLast) {
  History h;
  for (double t : {1.0, 1.2, 1.4, 5.0, 9.0, 9.5}) {
    Event p;
    p.time = t;
    p.kind = Kind::robot_path;
    p.robot = "R1";
    p.detail = "[[" + std::to_string(t) + ",0,0]]";
    h.push_back(p);
  }
  ThinningCounts c;
  const History t = thin(h, {}, &c);
  std::vector<double> kept;
  for (const auto& e : t) kept.push_back(e.time);
  EXPECT_EQ(kept, (std::vector<double>{1.4, 5.0, 9.5}));
  EXPECT_EQ(c.paths_dropped, 3u);
}

TEST(Thinning, AMissionKeepsItsFirstRoundsAndThoseUpToEachMilestone) {
  History h;
  h.push_back(of(0, Kind::mission_submitted, "M1", 0));
  for (std::uint32_t a = 1; a <= 30; ++a) {
    const double t = 5.0 * a;
    h.push_back(of(t, Kind::mission_offered, "M1", a));
    Event opened = of(t, Kind::step_opened, "M1", a);
    opened.name = "M1#" + std::to_string(a) + "/bids";
    opened.value = 5;  // its bound [s]
    h.push_back(opened);
    h.push_back(of(t + 1, Kind::mission_awarded, "M1", a, "R1"));
    Event closed = opened;
    closed.kind = Kind::step_closed;
    closed.time = t + (a == 20 ? 9 : 2);  // round 20's closes past its bound: the checker must see it
    h.push_back(closed);
    if (a == 22) h.pop_back();  // round 22's never closes
    if (a == 12) h.push_back(of(t + 3, Kind::mission_started, "M1", a, "R1"));
    if (a == 12) h.push_back(of(t + 4, Kind::mission_reallocated, "M1", a, "R1"));
  }
  h.push_back(of(200, Kind::mission_completed, "M1", 30, "R2"));
  ThinningCounts c;
  const History t = thin(h, {}, &c);
  std::set<std::uint32_t> rounds;
  for (const auto& e : t)
    if (e.kind == Kind::mission_offered) rounds.insert(e.auction);
  EXPECT_EQ(rounds, (std::set<std::uint32_t>{1, 2, 3, 10, 11, 12, 28, 29, 30}));
  EXPECT_EQ(c.round_events_dropped, 4u * (30u - 9u) - 1 - 2 - 1)
    << "round 22 closes nothing; round 20's late wait and round 22's open one stay";
  std::vector<std::string> steps;
  for (const auto& e : t)
    if (e.kind == Kind::step_opened && (e.auction == 20 || e.auction == 22)) steps.push_back(e.name);
  EXPECT_EQ(steps, (std::vector<std::string>{"M1#20/bids", "M1#22/bids"}));
  EXPECT_EQ(count(t, Kind::step_closed), 9u + 1u) << "the nine rounds kept, and round 20's late close";
  for (const auto k : {Kind::mission_submitted, Kind::mission_started, Kind::mission_reallocated, Kind::mission_completed})
    EXPECT_EQ(count(t, k), 1u);
  for (std::size_t i = 1; i < t.size(); ++i) EXPECT_LE(t[i - 1].time, t[i].time) << "in order";
  EXPECT_EQ(thin(t), t);
}

TEST(Thinning, ARoundKeepsItsFirstAwardsAndItsLast) {
  History h;
  h.push_back(of(0, Kind::mission_offered, "M1", 1));
  for (int n = 0; n < 6; ++n) {
    const std::string robot = "R" + std::to_string(n);
    h.push_back(of(5, Kind::mission_awarded, "M1", 1, robot));
    Event opened = of(5, Kind::step_opened, "M1", 1, robot);
    opened.name = "M1#1/award/" + std::to_string(n);
    opened.reason = "award";
    h.push_back(opened);
    Event closed = opened;
    closed.kind = Kind::step_closed;
    closed.reason = n < 5 ? "refused" : "confirmed";
    h.push_back(closed);
  }
  h.push_back(of(5, Kind::mission_started, "M1", 1, "R5"));
  const History t = thin(h);
  std::vector<std::string> awarded;
  for (const auto& e : t)
    if (e.kind == Kind::mission_awarded) awarded.push_back(e.robot);
  EXPECT_EQ(awarded, (std::vector<std::string>{"R0", "R1", "R5"}));
  EXPECT_EQ(count(t, Kind::step_opened), 3u);
  EXPECT_EQ(count(t, Kind::step_closed), 3u);
  EXPECT_EQ(thin(t), t);
}
