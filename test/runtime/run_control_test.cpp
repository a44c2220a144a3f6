// Requests to a run from another thread (what the dashboard does), carried in by the driving thread
// through the mission owners' intake: submit, withdraw, list, pause; refused requests change nothing;
// after the run's end, every request fails with RunEnded. And the recorder's live feed sees every event.

#include "history/live_feed.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"
#include "runtime/run_control.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <future>
#include <thread>

using namespace hemuro;
using namespace std::chrono_literals;

namespace {

const std::string source = HEMURO_SOURCE_DIR;

planning::MissionSpec inspection(const std::string& id, planning::Position at, double deadline = 200) {
  planning::MissionSpec spec;
  spec.offer.mission = id;
  spec.offer.task = "inspectPlace";
  spec.offer.goals = {{"BigRoom02", at}};
  spec.offer.deadline = deadline;
  return spec;
}

template <class T>
T answer(std::future<T> f) {
  if (f.wait_for(30s) != std::future_status::ready) throw std::runtime_error("no answer in 30 s");
  return f.get();
}

const history::MissionRow* row(const runtime::RunResult& r, const std::string& id) {
  auto it = std::find_if(r.missions.begin(), r.missions.end(), [&](const auto& m) { return m.id == id; });
  return it == r.missions.end() ? nullptr : &*it;
}

} // namespace

TEST(RunControl, MissionsSubmittedAndWithdrawnFromAnotherThreadGoThroughTheOwnersIntake) {
  const auto prepared = runtime::prepare_run(source + "/scenarios/empty.yaml");
  auto control = std::make_shared<runtime::RunControl>();
  auto feed = std::make_shared<history::LiveFeed>(1 << 20);
  ASSERT_TRUE(control->pause(true));  // the run holds its clock at 0 until the requests are in
  runtime::RunOptions options;
  options.control = control;
  options.live_feed = feed;
  options.drive.pace = 1000;
  auto running = std::async(std::launch::async, [&] { return runtime::run_scenario(prepared, options); });

  const auto booked = answer(control->submit("CStation1", inspection("X1", {0, 14, 0})));
  EXPECT_TRUE(booked.accepted) << booked.reason;
  const auto far = answer(control->submit("CStation1", inspection("X2", {5, 18, 0})));
  EXPECT_TRUE(far.accepted) << far.reason;
  const auto nobody = answer(control->submit("CStation9", inspection("X3", {0, 14, 0})));
  EXPECT_FALSE(nobody.accepted);
  EXPECT_NE(nobody.reason.find("CStation9"), std::string::npos) << nobody.reason;
  const auto again = answer(control->submit("CStation1", inspection("X1", {0, 14, 0})));
  EXPECT_FALSE(again.accepted) << "a mission id is booked once";
  const auto withdrawn = answer(control->withdraw("CStation1", "X2", "changed my mind"));
  EXPECT_TRUE(withdrawn.accepted) << withdrawn.reason;

  const auto listed = answer(control->missions());
  EXPECT_EQ(listed.size(), prepared.scenario.missions.size() + 2);
  EXPECT_TRUE(std::any_of(listed.begin(), listed.end(), [](const auto& m) { return m.spec.offer.mission == "X1"; }));
  EXPECT_TRUE(control->paused());
  ASSERT_TRUE(control->pause(false));

  const runtime::RunResult result = running.get();
  EXPECT_EQ(result.summary.end_reason, "all_missions_done");
  ASSERT_TRUE(row(result, "X1"));
  EXPECT_EQ(row(result, "X1")->status, "Complete");
  ASSERT_TRUE(row(result, "X2"));
  EXPECT_EQ(row(result, "X2")->status, "Cancelled");
  EXPECT_FALSE(row(result, "X3"));
  EXPECT_TRUE(result.summary.verdict.ok());

  // After the end: nothing more is taken.
  EXPECT_TRUE(control->ended());
  EXPECT_THROW(answer(control->submit("CStation1", inspection("X4", {0, 14, 0}))), runtime::RunEnded);
  EXPECT_THROW(answer(control->missions()), runtime::RunEnded);

  // The feed saw every event the history holds, then closed.
  std::vector<history::FedEvent> fed;
  while (feed->take(fed, 1 << 20, 0ms) > 0) {
  }
  EXPECT_TRUE(feed->closed_and_empty());
  EXPECT_EQ(feed->counters().dropped, 0u);
  EXPECT_GE(fed.size(), result.history.size() - 2) << "all but the closing's own events";
  for (std::size_t i = 0; i < fed.size(); ++i) ASSERT_EQ(fed[i].index, i);
}

TEST(RunControl, APausedRunHoldsItsClock) {
  const auto prepared = runtime::prepare_run(source + "/scenarios/empty.yaml");
  auto control = std::make_shared<runtime::RunControl>();
  control->pause(true);
  runtime::RunOptions options;
  options.control = control;
  options.drive.pace = 1000;
  std::atomic<double> reached{0};
  std::atomic<int> reports{0};
  options.on_progress = [&](const runtime::Progress& p) {
    reached = p.sim_time;
    ++reports;
  };
  auto running = std::async(std::launch::async, [&] { return runtime::run_scenario(prepared, options); });
  std::this_thread::sleep_for(300ms);  // paced at 1000x, an unpaused run would be far past 0 by now
  EXPECT_EQ(reached.load(), 0.0);
  EXPECT_GT(reports.load(), 0) << "the driver went on reporting while it held the clock";
  control->pause(false);
  const auto result = running.get();
  EXPECT_GT(result.summary.sim_end_s, 0.0);
}

TEST(RunControl, ARealTimeRunCannotPause) {
  runtime::RunControl control(false);
  EXPECT_FALSE(control.pause(true));
  EXPECT_FALSE(control.paused());
}

TEST(RunControl, ARealTimeRunTakesMissionsFromAnotherThreadToo) {
  const auto prepared = runtime::prepare_run(source + "/scenarios/empty.yaml");
  auto control = std::make_shared<runtime::RunControl>(false);
  runtime::RunOptions options;
  options.control = control;
  options.realtime = 50;
  auto running = std::async(std::launch::async, [&] { return runtime::run_scenario(prepared, options); });
  runtime::IntakeReply booked;
  for (int attempt = 0; attempt < 100; ++attempt) {  // until the owner is up in the directory
    booked = answer(control->submit("CStation1", inspection("RT1", {0, 14, 0})));
    if (booked.accepted) break;
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_TRUE(booked.accepted) << booked.reason;
  const auto result = running.get();
  ASSERT_TRUE(row(result, "RT1"));
  EXPECT_EQ(row(result, "RT1")->status, "Complete");
}
