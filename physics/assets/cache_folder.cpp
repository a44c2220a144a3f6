#include "physics/cache_folder.hpp"

#include <cstdlib>
#include <fstream>
#include <random>
#include <system_error>

namespace hemuro::physics {
namespace fs = std::filesystem;

fs::path default_cache_folder() {
  auto env = [](const char* name) -> const char* {
    const char* value = std::getenv(name);
    return value && *value ? value : nullptr;
  };
  if (const char* dir = env("HEMURO_CACHE_DIR")) return dir;
  if (const char* dir = env("XDG_CACHE_HOME")) return fs::path(dir) / "hemuro";
  if (const char* dir = env("HOME")) return fs::path(dir) / ".cache" / "hemuro";
  std::error_code ec;
  return fs::temp_directory_path(ec) / "hemuro-cache";
}

bool write_file_atomically(const fs::path& file, const std::string& content) {
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  std::random_device random;
  const fs::path temporary = file.parent_path() / (file.filename().string() + ".tmp" + std::to_string(random()));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) {
      fs::remove(temporary, ec);
      return false;
    }
  }
  fs::rename(temporary, file, ec);
  if (ec) {
    fs::remove(temporary, ec);
    return false;
  }
  return true;
}

} // namespace hemuro::physics
