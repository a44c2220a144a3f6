// libFuzzer target: a collision mesh read with assimp as the loaders read it. The first byte picks
// the format (by the file's extension), the rest is the file. A LoadError is the expected outcome.

#include "fuzz_files.hpp"
#include "physics/load_error.hpp"
#include "physics/mesh_loader.hpp"

#include <spdlog/spdlog.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = [] {
    spdlog::set_level(spdlog::level::off);
    return true;
  }();
  (void)quiet;
  if (size == 0) return 0;
  static const char* const extensions[] = {".stl", ".dae", ".obj", ".ply"};
  const auto file = hemuro::fuzz::write_input(std::string{"fuzz_input"} + extensions[data[0] % 4], data + 1, size - 1);
  try {
    hemuro::physics::read_mesh(file);
  } catch (const hemuro::physics::LoadError&) {
  }
  return 0;
}
