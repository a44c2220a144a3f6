#pragma once
// Paths and scratch files for the asset loader tests.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace hemuro::physics::test {

inline std::filesystem::path source_dir() { return HEMURO_SOURCE_DIR; }
inline std::filesystem::path fixtures_dir() { return source_dir() / "test" / "physics" / "fixtures"; }
inline std::filesystem::path models_urdf_dir() { return source_dir() / "models" / "urdf"; }
inline std::filesystem::path worlds_dir() { return source_dir() / "worlds"; }
// Third-party assets read in place, never copied into the repository; absent on users' machines.
inline std::filesystem::path realdata_dir() { return (source_dir() / ".." / "shared" / "realdata").lexically_normal(); }

#define HEMURO_REQUIRE_REALDATA(sub)                                                                      \
  do {                                                                                                    \
    if (!std::filesystem::exists(::hemuro::physics::test::realdata_dir() / (sub)))                       \
      GTEST_SKIP() << "third-party asset folder " << (::hemuro::physics::test::realdata_dir() / (sub))    \
                   << " is absent (it is read in place from ../shared/realdata, never part of the repo)"; \
  } while (false)

// A fresh directory under the system temp dir, removed at destruction.
class ScratchDir {
public:
  ScratchDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() / ("hemuro_assets_" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

  std::filesystem::path write(const std::string& relative, const std::string& content) const {
    const auto file = path_ / relative;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << content;
    return file;
  }

private:
  std::filesystem::path path_;
};

} // namespace hemuro::physics::test
