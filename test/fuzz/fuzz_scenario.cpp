// libFuzzer target: a scenario file, loaded and its positions resolved as `hemuro check` does before
// the world. A ConfigError is the expected outcome of bad input; anything else is a finding.

#include "config/config_error.hpp"
#include "config/scenario_file.hpp"
#include "fuzz_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = hemuro::fuzz::write_input("scenarios/fuzz_input.yaml", data, size);
  try {
    auto scenario = hemuro::config::load_scenario(file.string());
    hemuro::config::resolve_positions(scenario, {{"Reception", {0, 2, 0}}, {"Room01", {10.5, 5.5, 0}}});
  } catch (const hemuro::config::ConfigError&) {
  }
  return 0;
}
