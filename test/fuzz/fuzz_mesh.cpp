// libFuzzer target: a collision mesh read with assimp as the loaders read it. The first byte picks
// the format (by the file's extension: 0 STL, 1 Collada, 2 OBJ, 3 PLY), the rest is the file. A
// LoadError is the expected outcome.
//
// HEMURO_FUZZ_MESH_FORMATS (default "stl,dae,obj,ply") lists the formats fuzzed; inputs of the
// others are skipped. assimp 5.2.5's Collada and PLY importers hang, crash or abort on malformed
// files; physics/assets/importer_guard checks those formats before assimp sees them, and its
// findings (corpus/mesh/mesh_*.bin) seed every run.

#include "fuzz_files.hpp"
#include "physics/load_error.hpp"
#include "physics/mesh_loader.hpp"

#include <spdlog/spdlog.h>

#include <array>
#include <cstdlib>
#include <string>

namespace {

constexpr std::array<const char*, 4> extensions = {"stl", "dae", "obj", "ply"};

std::array<bool, 4> formats_fuzzed() {
  const char* listed = std::getenv("HEMURO_FUZZ_MESH_FORMATS");
  const std::string list = "," + std::string{listed ? listed : "stl,dae,obj,ply"} + ",";
  std::array<bool, 4> on{};
  for (std::size_t i = 0; i < extensions.size(); ++i) on[i] = list.find(std::string{","} + extensions[i] + ",") != list.npos;
  return on;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = [] {
    spdlog::set_level(spdlog::level::off);
    return true;
  }();
  (void)quiet;
  static const std::array<bool, 4> fuzzed = formats_fuzzed();
  if (size == 0 || !fuzzed[data[0] % 4]) return 0;
  const auto file = hemuro::fuzz::write_input(std::string{"fuzz_input."} + extensions[data[0] % 4], data + 1, size - 1);
  try {
    hemuro::physics::read_mesh(file);
  } catch (const hemuro::physics::LoadError&) {
  }
  return 0;
}
