#include "physics/assets/builtin_models.hpp"

#include "physics/cache_folder.hpp"

#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <system_error>

namespace hemuro::physics {
namespace fs = std::filesystem;

namespace {

const char* kConfig = R"(<?xml version="1.0"?>
<model><name>{NAME}</name><version>1.0</version><sdf version="1.6">model.sdf</sdf>
<description>hemuro's copy of Gazebo's built-in model</description></model>
)";

const std::map<std::string, std::string>& builtin_sdf() {
  static const std::map<std::string, std::string> models{
    {"ground_plane", R"(<?xml version="1.0"?>
<sdf version="1.6">
  <model name="ground_plane">
    <static>true</static>
    <link name="link">
      <collision name="collision">
        <geometry><plane><normal>0 0 1</normal><size>100 100</size></plane></geometry>
      </collision>
    </link>
  </model>
</sdf>
)"},
    {"sun", R"(<?xml version="1.0"?>
<sdf version="1.6">
  <light type="directional" name="sun">
    <cast_shadows>true</cast_shadows>
    <pose>0 0 10 0 0 0</pose>
    <diffuse>0.8 0.8 0.8 1</diffuse>
    <specular>0.2 0.2 0.2 1</specular>
    <direction>-0.5 0.1 -0.9</direction>
  </light>
</sdf>
)"}};
  return models;
}

bool holds(const fs::path& file, const std::string& content) {
  std::ifstream in(file, std::ios::binary);
  return in && std::string(std::istreambuf_iterator<char>(in), {}) == content;
}

} // namespace

std::optional<fs::path> builtin_model(const std::string& name) {
  const auto found = builtin_sdf().find(name);
  if (found == builtin_sdf().end()) return std::nullopt;
  static std::mutex mutex;
  std::lock_guard lock(mutex);
  std::string config = kConfig;
  config.replace(config.find("{NAME}"), 6, name);
  for (const fs::path& root : {default_cache_folder(), fs::temp_directory_path() / "hemuro-cache"}) {
    const fs::path dir = root / "builtin_models" / name;
    bool ok = true;
    for (const auto& [file, content] : {std::pair{dir / "model.config", config}, std::pair{dir / "model.sdf", found->second}})
      if (!holds(file, content)) ok = ok && write_file_atomically(file, content);
    if (ok) return dir;
  }
  return std::nullopt;
}

} // namespace hemuro::physics
