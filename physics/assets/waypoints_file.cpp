#include "physics/waypoints_file.hpp"

#include "input/input_error.hpp"
#include "input/yaml_file.hpp"
#include "physics/load_error.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

namespace hemuro::physics {
namespace fs = std::filesystem;

namespace {

std::string at(const YAML::Mark& mark) {
  if (mark.is_null()) return "";
  return fmt::format(" (line {}, column {})", mark.line + 1, mark.column + 1);
}

Vec3 read_position(const fs::path& file, const std::string& entry, const YAML::Node& value) {
  if (!value.IsSequence() || value.size() != 3)
    throw LoadError(file.string(), entry, "expected a position [x, y, z] of three numbers" + at(value.Mark()));
  Vec3 p;
  for (std::size_t i = 0; i < 3; ++i) {
    try {
      p[static_cast<int>(i)] = value[i].as<double>();
    } catch (const YAML::Exception&) {
      throw LoadError(file.string(), entry,
                      fmt::format("coordinate {} is not a number{}", "xyz"[i], at(value[i].Mark())));
    }
    if (!std::isfinite(p[static_cast<int>(i)]))
      throw LoadError(file.string(), entry, fmt::format("coordinate {} is not finite{}", "xyz"[i], at(value[i].Mark())));
  }
  return p;
}

} // namespace

fs::path default_waypoints_file(const fs::path& world_file) {
  return world_file.parent_path() / (world_file.stem().string() + ".waypoints.yaml");
}

std::map<std::string, Vec3> load_waypoints(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw LoadError(file.string(), "", "waypoints file does not exist");
  YAML::Node root;
  try {
    root = input::load_yaml_file(file);
  } catch (const input::InputError& e) {
    std::string element;
    for (const auto& part : e.path()) element += (element.empty() ? "" : "/") + part;
    if (element.empty()) throw LoadError(file.string(), e.line() > 0 ? fmt::format("line {}", e.line()) : "", e.message());
    throw LoadError(file.string(), element, e.line() > 0 ? fmt::format("{} (line {})", e.message(), e.line()) : e.message());
  }
  if (!root.IsMap() || !root["waypoints"])
    throw LoadError(file.string(), "waypoints", "no top-level 'waypoints:' map");
  const YAML::Node list = root["waypoints"];
  if (!list.IsMap()) throw LoadError(file.string(), "waypoints", "'waypoints' is not a map of name -> [x, y, z]" + at(list.Mark()));

  std::map<std::string, Vec3> waypoints;
  for (const auto& item : list) {
    std::string name;
    try {
      name = item.first.as<std::string>();
    } catch (const YAML::Exception&) {
      throw LoadError(file.string(), "waypoints", "a waypoint name is not a string" + at(item.first.Mark()));
    }
    const std::string entry = "waypoints/" + name;
    if (name.empty()) throw LoadError(file.string(), entry, "empty waypoint name" + at(item.first.Mark()));
    if (waypoints.contains(name)) throw LoadError(file.string(), entry, "duplicate waypoint" + at(item.first.Mark()));
    waypoints.emplace(name, read_position(file, entry, item.second));
  }
  return waypoints;
}

} // namespace hemuro::physics
