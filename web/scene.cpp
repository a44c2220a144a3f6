#include "web/scene.hpp"

#include "planning/decomposition.hpp"
#include "report/charts.hpp"
#include "report/palette.hpp"
#include "runtime/outputs.hpp"
#include "runtime/run_actors.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <stdexcept>

namespace hemuro::web {

namespace {

using nlohmann::json;

json position_json(const planning::Position& p) { return json::array({p.x, p.y, p.z}); }

planning::Position position_of(const json& j) {
  if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() || !j[2].is_number())
    throw std::runtime_error("a position must be [x, y, z]");
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

} // namespace

Scene scene_of(const config::Scenario& scenario, const physics::StaticWorld& world) {
  Scene s;
  s.scenario = scenario.name;
  for (const auto& r : scenario.robots) {
    const auto& model = scenario.models.at(r.model);
    s.robots.push_back({r.name, r.model, std::string(planning::to_string(model.category)), report::colours::robot(s.robots.size())});
    for (const auto& [task, spec] : model.tasks) {
      if (planning::is_internal(spec)) s.internal_tasks.insert(task);
      else s.tasks[task].insert(planning::goals_needed(model, spec));
    }
  }
  for (const auto& [name, p] : world.waypoints) s.positions[name] = {p.x(), p.y(), p.z()};
  for (const auto& [name, p] : scenario.positions) s.positions[name] = p;
  for (const auto& st : scenario.stations) {
    SceneStation station{st.name, st.position.value, {}};
    // As the station names them in the history (actors/charging_station.cpp).
    for (const auto& spot : st.spots) station.spots.push_back({st.name + "/" + spot.spec.name, spot.spec.position});
    s.stations.push_back(std::move(station));
  }
  s.owners = runtime::owner_names(scenario);
  s.map_svg = report::map_svg(report::RunStory{}, world, scenario);
  return s;
}

std::string to_json(const Scene& scene) {
  json j;
  j["scenario"] = scene.scenario;
  j["robots"] = json::array();
  for (const auto& r : scene.robots)
    j["robots"].push_back({{"name", r.name}, {"model", r.model}, {"category", r.category}, {"colour", r.colour}});
  j["palette"] = json::object();
  for (const auto& [state, colour] : report::colours::states()) j["palette"][state] = colour;
  j["positions"] = json::object();
  for (const auto& [name, p] : scene.positions) j["positions"][name] = position_json(p);
  j["stations"] = json::array();
  for (const auto& st : scene.stations) {
    json spots = json::array();
    for (const auto& spot : st.spots) spots.push_back({{"name", spot.name}, {"at", position_json(spot.position)}});
    j["stations"].push_back({{"name", st.name}, {"at", position_json(st.position)}, {"spots", spots}});
  }
  j["owners"] = scene.owners;
  j["tasks"] = json::object();
  for (const auto& [task, counts] : scene.tasks) j["tasks"][task] = counts;
  j["internal_tasks"] = scene.internal_tasks;
  j["map_svg"] = scene.map_svg;
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

Scene read_scene(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read (hemuro run writes it beside the history)");
  const json j = json::parse(in, nullptr, false);
  auto fail = [&](const std::string& what) { return std::runtime_error(file.string() + ": " + what); };
  if (!j.is_object()) throw fail("not a JSON object");
  try {
    Scene s;
    s.scenario = j.at("scenario").get<std::string>();
    for (const auto& r : j.at("robots"))
      s.robots.push_back({r.at("name").get<std::string>(), r.at("model").get<std::string>(), r.at("category").get<std::string>(),
                          r.contains("colour") ? r.at("colour").get<std::string>() : report::colours::robot(s.robots.size())});
    for (const auto& [name, p] : j.at("positions").items()) s.positions[name] = position_of(p);
    for (const auto& st : j.at("stations")) {
      SceneStation station{st.at("name").get<std::string>(), position_of(st.at("at")), {}};
      for (const auto& spot : st.at("spots")) station.spots.push_back({spot.at("name").get<std::string>(), position_of(spot.at("at"))});
      s.stations.push_back(std::move(station));
    }
    s.owners = j.at("owners").get<std::vector<std::string>>();
    for (const auto& [task, counts] : j.at("tasks").items()) s.tasks[task] = counts.get<std::set<std::size_t>>();
    // Written since the internal tasks were left out of `tasks`; an older scene.json listed them there.
    if (j.contains("internal_tasks")) s.internal_tasks = j.at("internal_tasks").get<std::set<std::string>>();
    for (const auto own : {planning::charging_task, planning::emergency_task})
      if (s.tasks.erase(std::string(own))) s.internal_tasks.insert(std::string(own));
    s.map_svg = j.at("map_svg").get<std::string>();
    return s;
  } catch (const json::exception& e) {
    throw fail(e.what());
  } catch (const std::runtime_error& e) {
    throw fail(e.what());
  }
}

void write_scene(const std::filesystem::path& file, const Scene& scene) {
  runtime::write_output(file, to_json(scene) + '\n');
}

} // namespace hemuro::web
