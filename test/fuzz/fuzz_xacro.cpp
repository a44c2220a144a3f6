// libFuzzer target: a xacro document, expanded as the URDF loader expands one (its includes, $(find)
// and $(arg) resolved against the test fixtures' packages). A LoadError is the expected outcome.

#include "fuzz_files.hpp"
#include "physics/load_error.hpp"
#include "physics/xacro.hpp"

#include <spdlog/spdlog.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = [] {
    spdlog::set_level(spdlog::level::off);
    return true;
  }();
  (void)quiet;
  const auto file = hemuro::fuzz::write_input("fuzz_input.urdf.xacro", data, size);
  const hemuro::fuzz::fs::path source = HEMURO_SOURCE_DIR;
  hemuro::physics::XacroOptions options;
  options.args = {{"prefix", "r1_"}, {"arm", "true"}};
  options.package_paths = {source / "test" / "physics" / "fixtures" / "xacro" / "ws"};
  try {
    hemuro::physics::expand_xacro(file, options);
  } catch (const hemuro::physics::LoadError&) {
  }
  return 0;
}
