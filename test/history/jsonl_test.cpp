// history.jsonl: every field survives a round trip; bad lines are named.

#include "history/jsonl.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace hemuro::history;

TEST(HistoryJsonl, EveryFieldSurvivesARoundTrip) {
  Event e;
  e.time = 12.5;
  e.kind = Kind::execution_ended;
  e.mission = "M01";
  e.auction = 3;
  e.owner = "CStation1";
  e.robot = "Thor";
  e.station = "CStation1/Spot1";
  e.name = "moveBaseGoal";
  e.reason = "low_battery";
  e.detail = "battery 29.00 %";
  e.ok = true;
  e.value = 42.25;
  e.position = {1.5, -2.0, 0.25};
  e.yaw = 0.5;
  e.battery = 29.0;
  EXPECT_EQ(from_json_line(to_json_line(e)), e);
  Event defaults;
  defaults.kind = Kind::run_ended;
  EXPECT_EQ(from_json_line(to_json_line(defaults)), defaults);
}

TEST(HistoryJsonl, EveryKindHasAName) {
  for (int k = 0; k <= static_cast<int>(Kind::reservation_lapsed); ++k) {
    const auto kind = static_cast<Kind>(k);
    ASSERT_NE(to_string(kind), "?");
    EXPECT_EQ(parse_kind(to_string(kind)), kind);
  }
  EXPECT_FALSE(parse_kind("no_such_kind"));
}

TEST(HistoryJsonl, InvalidUtf8IsReplacedNotThrown) {
  Event e;
  e.robot = "Th\xff" "or";
  EXPECT_NO_THROW(from_json_line(to_json_line(e)));
}

TEST(HistoryJsonl, BadLinesNameTheFileAndLine) {
  const auto file = std::filesystem::temp_directory_path() / "hemuro_history_bad.jsonl";
  {
    std::ofstream out(file);
    out << R"({"t": 1, "kind": "run_started"})" << '\n' << R"({"t": 2, "kind": "teleported"})" << '\n';
  }
  try {
    read_jsonl(file);
    FAIL() << "an unknown kind must be refused";
  } catch (const HistoryError& err) {
    EXPECT_NE(std::string{err.what()}.find("hemuro_history_bad.jsonl:2: unknown kind 'teleported'"), std::string::npos)
      << err.what();
  }
  std::filesystem::remove(file);
}
