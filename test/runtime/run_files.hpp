#pragma once
// Scratch folders for runs' outputs, and reading those outputs back.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

namespace hemuro::test {

// A fresh, empty folder under the system temp dir, one per test process.
inline std::filesystem::path scratch(const std::string& suite, const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / ("hemuro_" + suite + "_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(p);
  return p;
}

inline std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// events.log without `[SYSTEM] Log started at: <wall clock>`.
inline std::string without_first_line(const std::string& text) { return text.substr(text.find('\n') + 1); }

} // namespace hemuro::test
