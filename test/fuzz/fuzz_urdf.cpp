// libFuzzer target: a URDF, loaded as a robot's collision geometry (meshes resolved against the
// project's models and the test fixtures' packages). A LoadError is the expected outcome.

#include "fuzz_files.hpp"
#include "physics/load_error.hpp"
#include "physics/urdf_loader.hpp"

#include <spdlog/spdlog.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = [] {
    spdlog::set_level(spdlog::level::off);
    return true;
  }();
  (void)quiet;
  const auto file = hemuro::fuzz::write_input("fuzz_input.urdf", data, size);
  const hemuro::fuzz::fs::path source = HEMURO_SOURCE_DIR;
  try {
    hemuro::physics::load_urdf(file, {source / "models", source / "test" / "physics" / "fixtures" / "urdf" / "packages"});
  } catch (const hemuro::physics::LoadError&) {
  }
  return 0;
}
