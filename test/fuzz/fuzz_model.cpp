// libFuzzer target: a robot model file. A ConfigError is the expected outcome of bad input.

#include "config/config_error.hpp"
#include "config/model_file.hpp"
#include "fuzz_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = hemuro::fuzz::write_input("fuzz_model.yaml", data, size);
  try {
    hemuro::config::load_robot_model(file.string());
  } catch (const hemuro::config::ConfigError&) {
  }
  return 0;
}
