#pragma once
// Scenario and model files as a hostile user would write them (issue 9), generated small at test
// time, never checked in. The config tests load them, the CLI tests run `hemuro check` and `hemuro run`
// on them, and bench_hostile_input measures their time and memory. Each case states the error it
// must give: the file, the line and the entry it names, and a part of the message.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace hemuro::test::hostile {

namespace fs = std::filesystem;

struct Written {
  fs::path scenario;      // what to load or check
  fs::path error_file;    // the file the error names
  int line = 0;           // the line it names (0: none)
};

struct Case {
  std::string name;
  std::string entry;      // the entry the error names ("": none)
  std::string message;    // a part of the message
  std::function<Written(const fs::path& dir)> write;

  friend std::ostream& operator<<(std::ostream& out, const Case& c) { return out << c.name; }
};

inline fs::path write_file(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

// The 1-based line of the first occurrence of `needle`.
inline int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  if (at == std::string::npos) return -1;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

using Sections = std::vector<std::pair<std::string, std::string>>;

// A valid scenario, as `key: value` lines; `changes` replace sections or add them at the end.
inline std::string scenario(const Sections& changes = {}) {
  const std::string models = (fs::path(HEMURO_SOURCE_DIR) / "models" / "generic_ugv.yaml").string();
  Sections sections = {
    {"name", "hostile"},
    {"seed", "3"},
    {"positions", "\n  A: [0, 0]\n  B: [10, 0]\n  CS: [5, 5]"},
    {"models", "\n  - " + models},
    {"robots", "\n  - {name: R1, model: generic_ugv, start: A, battery: 80}"},
    {"stations", "\n  - {name: CS1, position: CS}"},
    {"missions", "\n  - {task: inspectPlace, goals: [B], deadline: 50, owner: CS1}"},
  };
  for (const auto& [key, value] : changes) {
    auto it = std::find_if(sections.begin(), sections.end(), [&](const auto& s) { return s.first == key; });
    if (it == sections.end()) sections.emplace_back(key, value);
    else it->second = value;
  }
  std::string text;
  for (const auto& [key, value] : sections) text += key + ": " + value + "\n";
  return text;
}

inline std::string repeated(const std::string& piece, std::size_t times, const std::string& separator = "") {
  std::string out;
  for (std::size_t i = 0; i < times; ++i) out += (i ? separator : "") + piece;
  return out;
}

// A scenario in `dir`/scenario.yaml; the error is expected on the line holding `at` (none if empty).
inline std::function<Written(const fs::path&)> scenario_case(Sections changes, std::string at) {
  return [changes, at](const fs::path& dir) {
    const std::string text = scenario(changes);
    const fs::path file = write_file(dir / "scenario.yaml", text);
    return Written{file, file, at.empty() ? 0 : line_of(text, at)};
  };
}

inline std::vector<Case> cases() {
  const std::string four = "\n  - {task: inspectPlace, goals: [B], deadline: 50, owner: CS1}"
                           "\n  - {task: measureTemperature, goals: [B], deadline: 50, owner: CS1}"
                           "\n  - {task: deliverSmallSample, goals: [A, B], deadline: 90, owner: CS1}"
                           "\n  - {task: deliverBigSample, goals: [B, A], deadline: 90, owner: CS1}";
  std::vector<Case> all;

  all.push_back({"repeat_bomb", "tasks.inspectPlace[0].steps[0]",
                 "the task has 2000000 steps with its repeats, more than the limit of 10000", [](const fs::path& dir) {
                   const std::string model =
                     "model: bomb_ugv\ncategory: ugv\natomic_tasks:\n"
                     "  goTo: {action: drive, cost_per_m: 0.4, estimate_speed: 1.0}\n"
                     "  takePicture: {action: timed, cost: 1, duration: 1}\n"
                     "tasks:\n"
                     "  inspectPlace: [{repeat: 1000, steps: [{repeat: 1000, steps: [{repeat: 1000, steps: [goTo, "
                     "takePicture]}]}]}]\n";
                   const fs::path model_file = write_file(dir / "bomb_model.yaml", model);
                   const fs::path file = write_file(
                     dir / "scenario.yaml",
                     scenario({{"models", "\n  - bomb_model.yaml"},
                               {"robots", "\n  - {name: R1, model: bomb_ugv, start: A}"}}));
                   return Written{file, model_file, line_of(model, "inspectPlace:")};
                 }});
  all.push_back({"missions_1e9", "missions",
                 "4 missions in 250000000 rounds make 1000000000 with 1 robot and 1 station: a run would need about",
                 scenario_case({{"missions", four}, {"mission_rounds", "250000000"}}, "  - {task:")});
  all.push_back({"mission_rounds_2e9", "mission_rounds", "must be between 1 and 1000000000",
                 scenario_case({{"missions", four}, {"mission_rounds", "2000000000"}}, "mission_rounds:")});
  all.push_back({"missions_1e7", "missions", "1000 missions in 10000 rounds make 10000000 with 1 robot",
                 scenario_case({{"missions", repeated("\n  - {task: inspectPlace, goals: [B], deadline: 50, owner: CS1}", 1000)},
                                {"mission_rounds", "10000"}},
                               "  - {task:")});
  all.push_back({"status_period_1ns", "status.period", "must be between 0.001 and 1000000 (got 1e-09)",
                 scenario_case({{"status", "{period: 1e-9}"}}, "status:")});
  all.push_back({"charge_tick_1ns", "battery.charge_tick", "must be between 0.001 and 1000000 (got 1e-09)",
                 scenario_case({{"battery", "{charge_tick: 0.000000001}"}}, "battery: {")});
  all.push_back({"huge_max_time_no_bidder", "run.max_time", "must be between 0.001 and 1000000 (got 1000000000000)",
                 scenario_case({{"missions", "\n  - {task: inspectPlace, goals: [B], deadline: 0.5, owner: CS1}"},
                                {"run", "{max_time: 1e12}"}},
                               "run:")});
  all.push_back({"event_rate", "status.period",
                 "the run's timers would fire 1.2e+06 times per simulated second (mostly status reports of 400 robots "
                 "every 0.001 s: 4e+05), more than the limit of 1e+06; lengthen status.period (to at least 0.002 s here)",
                 [](const fs::path& dir) {
                   std::string robots;
                   for (int i = 0; i < 400; ++i)
                     robots += "\n  - {name: R" + std::to_string(i) + ", model: generic_ugv, start: A}";
                   const std::string text = scenario({{"robots", robots},
                                                      {"status", "{period: 0.001}"},
                                                      {"battery", "{check_period: 0.001, charge_tick: 0.001}"}});
                   const fs::path file = write_file(dir / "scenario.yaml", text);
                   return Written{file, file, line_of(text, "status:")};
                 }});
  all.push_back({"alias_bomb", "laughs.l5[1]", "more than 250000 YAML nodes (the alias *l4 repeats 111111)",
                 [](const fs::path& dir) {
                   std::string laughs = "\n  l0: &l0 [" + repeated("lol", 10, ", ") + "]";
                   for (int i = 1; i < 10; ++i)
                     laughs += "\n  l" + std::to_string(i) + ": &l" + std::to_string(i) + " [" +
                               repeated("*l" + std::to_string(i - 1), 10, ", ") + "]";
                   const std::string text = scenario({{"laughs", laughs}});
                   const fs::path file = write_file(dir / "scenario.yaml", text);
                   return Written{file, file, line_of(text, "l5:")};
                 }});
  all.push_back({"nested_100_deep", "positions.A" + repeated("[0]", 30), "nested more than 32 levels deep",
                 scenario_case({{"positions", "\n  A: " + repeated("[", 100) + repeated("]", 100)}}, "  A:")});
  all.push_back({"nested_1e5_deep", "positions.A", "more than 65536 bytes follow without a complete value",
                 scenario_case({{"positions", "\n  A: " + repeated("[", 100000) + repeated("]", 100000)}}, "  A:")});
  all.push_back({"duplicate_key", "seed", "duplicate key 'seed', at lines 2 and 15",
                 scenario_case({{"missions", "\n  - {task: inspectPlace, goals: [B], deadline: 50, owner: CS1}\nseed: 4"}},
                               "seed: 4")});
  all.push_back({"scenario_1TiB", "", "is 1099511627776 bytes; the limit is", [](const fs::path& dir) {
                   // Sparse: it takes no disk, and is refused by its size before a byte is read.
                   const fs::path file = write_file(dir / "big.yaml", scenario() + "# ");
                   fs::resize_file(file, 1ull << 40);
                   return Written{file, file, 0};
                 }});
  all.push_back({"a_directory", "", "is a directory, not a file", [](const fs::path& dir) {
                   fs::create_directories(dir / "folder.yaml");
                   return Written{dir / "folder.yaml", dir / "folder.yaml", 0};
                 }});
  all.push_back({"dev_null", "", "is a character device, not a file",
                 [](const fs::path&) { return Written{"/dev/null", "/dev/null", 0}; }});
  all.push_back({"extends_symlink_loop", "extends", "loop.yaml' cannot be read: Too many levels of symbolic links",
                 [](const fs::path& dir) {
                   fs::create_symlink("loop.yaml", dir / "loop.yaml");
                   const std::string text = "extends: loop.yaml\n" + scenario();
                   const fs::path file = write_file(dir / "scenario.yaml", text);
                   return Written{file, file, 1};
                 }});
  all.push_back({"extends_chain_of_10", "extends", "more than 8 files extend each other", [](const fs::path& dir) {
                   for (int i = 1; i < 10; ++i)
                     write_file(dir / ("layer" + std::to_string(i) + ".yaml"),
                                "extends: layer" + std::to_string(i + 1) + ".yaml\n");
                   write_file(dir / "layer10.yaml", scenario());
                   const fs::path file = write_file(dir / "scenario.yaml", "extends: layer1.yaml\n");
                   return Written{file, dir / "layer7.yaml", 1};
                 }});
  all.push_back({"model_file_is_a_directory", "models[0]", "folder.yaml' is a directory, not a file",
                 [](const fs::path& dir) {
                   fs::create_directories(dir / "folder.yaml");
                   const std::string text = scenario({{"models", "\n  - folder.yaml"}});
                   const fs::path file = write_file(dir / "scenario.yaml", text);
                   return Written{file, file, line_of(text, "  - folder.yaml")};
                 }});
  all.push_back({"robot_name_not_utf8", "robots[0].name", "the value is not UTF-8 text",
                 scenario_case({{"robots", "\n  - {name: R\xff" "1, model: generic_ugv, start: A}"}}, "  - {name: R")});
  all.push_back({"robot_name_terminal_escape", "robots[0].name", "a name must be printable text",
                 scenario_case({{"robots", "\n  - {name: \"\\e[2J\", model: generic_ugv, start: A}"}}, "  - {name: ")});
  all.push_back({"deadline_9_2e9", "missions[0].deadline", "must be between 0.001 and 1000000 (got 9200000000)",
                 scenario_case({{"missions", "\n  - {task: inspectPlace, goals: [B], deadline: 9.2e9, owner: CS1}"}},
                               "  - {task:")});
  all.push_back({"name_absolute_path", "name", "a scenario name names its output folder",
                 scenario_case({{"name", "/somewhere/else"}}, "name:")});
  all.push_back({"name_with_dotdot", "name", "a scenario name names its output folder",
                 scenario_case({{"name", "../../escaped"}}, "name:")});
  return all;
}

} // namespace hemuro::test::hostile
