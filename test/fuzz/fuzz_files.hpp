#pragma once
// The loaders under fuzzing read files: each input is written to a file in a folder of this process
// (removed at exit), laid out like the repository so that relative paths in the seeds resolve:
// scenarios/ holds copies of the repository's scenarios, models/ and worlds/ link to the real ones.

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace hemuro::fuzz {

namespace fs = std::filesystem;

inline const fs::path& root() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("hemuro_fuzz_" + std::to_string(getpid()));
    const fs::path source = HEMURO_SOURCE_DIR;
    fs::create_directories(d / "scenarios");
    for (const auto& f : fs::directory_iterator(source / "scenarios"))
      fs::copy_file(f.path(), d / "scenarios" / f.path().filename(), fs::copy_options::overwrite_existing);
    fs::create_directory_symlink(source / "models", d / "models");
    fs::create_directory_symlink(source / "worlds", d / "worlds");
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(dir, ec);
    });
    return d;
  }();
  return dir;
}

// Writes the input to root()/relative and returns its path.
inline fs::path write_input(const std::string& relative, const std::uint8_t* data, std::size_t size) {
  const fs::path file = root() / relative;
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                               static_cast<std::streamsize>(size));
  return file;
}

} // namespace hemuro::fuzz
