#pragma once
// What the dashboard knows of a run besides its events: the robots (name,
// model, category), the named positions and stations, the mission owners, the
// tasks the fleet can do (with the goals each needs), and the map (SVG, from
// the report's map, report/charts.hpp), and the colours the report gives the
// robots and the states (report/palette.hpp), so that a colour means the same on
// the page and in the report. Written beside a run's outputs as scene.json so
// that `hemuro serve` can replay it without the scenario.

#include "config/scenario.hpp"
#include "physics/static_world.hpp"
#include "planning/position.hpp"

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace hemuro::web {

struct SceneRobot {
  std::string name;
  std::string model;
  std::string category;   // ugv | uav
  std::string colour;     // its colour in the report too (report/palette.hpp)
};

struct SceneSpot {
  std::string name;       // "Station/Spot", as the history names it
  planning::Position position;
};

struct SceneStation {
  std::string name;
  planning::Position position;
  std::vector<SceneSpot> spots;
};

struct Scene {
  std::string scenario;
  std::vector<SceneRobot> robots;                          // in scenario order
  std::map<std::string, planning::Position> positions;     // named positions a goal may name
  std::vector<SceneStation> stations;
  std::vector<std::string> owners;                         // agents that take missions (protocols/intake.hpp)
  std::map<std::string, std::set<std::size_t>> tasks;      // task -> goal counts some robot model needs for it
                                                           // (missions may ask for these)
  std::set<std::string> internal_tasks;                    // the robots' own (planning::is_internal): never a mission
  std::string map_svg;                                     // with g.frame[data-x0][data-y1][data-ppm]
};

Scene scene_of(const config::Scenario& scenario, const physics::StaticWorld& world);

std::string to_json(const Scene& scene);
// Throws std::runtime_error naming `file` and what is wrong.
Scene read_scene(const std::filesystem::path& file);
void write_scene(const std::filesystem::path& file, const Scene& scene);

} // namespace hemuro::web
