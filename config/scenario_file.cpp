#include "config/scenario_file.hpp"

#include "config/limits.hpp"
#include "config/memory_estimate.hpp"
#include "config/model_file.hpp"
#include "config/parameter_effects.hpp"
#include "config/reference_results.hpp"
#include "config/scenario_faults.hpp"
#include "config/scenario_name.hpp"
#include "config/workload.hpp"
#include "config/yaml_entry.hpp"
#include "planning/allocation.hpp"
#include "planning/decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <set>
#include <unordered_map>

namespace hemuro::config {

namespace fs = std::filesystem;

namespace {

constexpr std::initializer_list<const char*> top_level_keys = {
  "name", "extends", "parameters", "seed", "world", "positions", "models", "robots", "robot_count", "stations",
  "missions", "mission_rounds", "auction", "battery", "noise", "status", "physics", "run", "references", "faults",
  "supervision"};

// Top-level sections, each from the file that set it last (`extends:` layering).
using Sections = std::map<std::string, Entry>;

std::string relative_to(const std::string& file, const std::string& path) {
  fs::path p = path;
  if (p.is_relative()) p = fs::path(file).parent_path() / p;
  return p.lexically_normal().string();
}

void read_layers(const std::string& file, Sections& sections, std::vector<Layer>& layers, std::set<std::string>& visiting) {
  std::error_code ec;
  const std::string key = fs::weakly_canonical(fs::path(file), ec).string();
  if (ec) throw ConfigError(file, 0, "", "cannot be read: " + ec.message());
  if (!visiting.insert(key).second) throw ConfigError(file, 0, "extends", "extends itself (a cycle)");
  const Entry root = Entry::load_file(file);
  root.only_keys(top_level_keys);
  if (auto base = root.find("extends")) {
    if (visiting.size() >= static_cast<std::size_t>(limits::max_extends_depth))
      base->fail("more than " + std::to_string(limits::max_extends_depth) + " files extend each other; that is the limit");
    const std::string base_file = relative_to(file, base->as_string());
    try {
      read_layers(base_file, sections, layers, visiting);
    } catch (const ConfigError& e) {
      // A problem of the base file as a whole (missing, a directory, a symlink loop) names this entry.
      if (e.file() != base_file || e.line() != 0 || !e.entry().empty()) throw;
      base->fail(e.message() == "no such file" ? "no such file '" + base_file + "'" : "'" + base_file + "' " + e.message());
    }
  }
  Layer layer{file, {}};
  for (auto& [name, entry] : root.members())
    if (name != "extends") {
      // Not insert_or_assign: assigning a YAML::Node rebinds the node it shares with the base layer's entry.
      sections.erase(name);
      sections.emplace(name, entry);
      layer.sections.emplace(name, entry);
    }
  layers.push_back(std::move(layer));
}

PositionRef read_position(const Entry& e) {
  PositionRef ref;
  ref.entry = e.path();
  ref.line = e.line();
  if (e.is_scalar()) {
    ref.name = e.as_string();
    return ref;
  }
  const auto xyz = e.as_doubles();
  if (xyz.size() < 2 || xyz.size() > 3) e.fail("a position is a name or [x, y] or [x, y, z] in metres");
  for (const Entry& c : e.items()) c.in_range(-limits::max_coordinate, limits::max_coordinate);
  ref.value = planning::Position{xyz[0], xyz[1], xyz.size() == 3 ? xyz[2] : 0.0};
  ref.resolved = true;
  return ref;
}

std::vector<planning::Category> read_categories(const Entry& e) {
  std::vector<planning::Category> out;
  for (const auto& text : e.as_strings()) {
    auto c = planning::parse_category(text);
    if (!c) e.fail("unknown category '" + text + "' (known: ugv, uav)");
    out.push_back(*c);
  }
  return out;
}

void read_world(const Entry& e, Scenario& s) {
  e.only_keys({"kind", "file", "model_paths", "waypoints", "backend"});
  s.world.kind = e.get("kind", "empty");
  if (s.world.kind != "empty" && s.world.kind != "sdf")
    e.at("kind").fail("unknown world kind '" + s.world.kind + "' (known: empty, sdf)");
  if (s.world.kind == "sdf") {
    s.world.file = relative_to(e.file(), e.at("file").as_string());
    if (auto mp = e.find("model_paths"))
      for (const auto& p : mp->as_strings()) s.world.model_paths.push_back(relative_to(e.file(), p));
    if (auto w = e.find("waypoints")) s.world.waypoints = relative_to(e.file(), w->as_string());
  } else if (e.has("file")) {
    e.at("file").fail("an empty world has no file (use kind: sdf)");
  }
  s.world.backend = e.get("backend", "");
  if (!s.world.backend.empty() && s.world.backend != "kinematic" && s.world.backend != "bullet" &&
      s.world.backend != "ros")
    e.at("backend").fail("unknown backend '" + s.world.backend + "' (known: kinematic, bullet, ros)");
  if (s.world.kind == "empty" && s.world.backend == "bullet")
    e.at("backend").fail("the bullet backend needs a world with geometry (kind: sdf)");
}

// A scenario's own limits for a model's motion (a sweep over speeds needs no copy of the model file).
void override_motion(const Entry& e, planning::MotionSpec& motion) {
  e.only_keys({"max_speed", "max_accel", "max_yaw_rate"});
  if (auto v = e.find("max_speed")) motion.max_speed = v->in_range(0.001, 100);
  if (auto v = e.find("max_accel")) motion.max_accel = v->in_range(0.001, 1000);
  if (auto v = e.find("max_yaw_rate")) motion.max_yaw_rate = v->in_range(0.001, 100);
}

void read_models(const Entry& e, Scenario& s) {
  const auto items = e.items();
  if (items.size() > limits::max_model_files)
    e.fail("more than " + std::to_string(limits::max_model_files) + " model files; that is the limit");
  for (const Entry& item : items) {
    if (item.is_map()) item.only_keys({"file", "motion"});
    const Entry file_entry = item.is_map() ? item.at("file") : item;
    const std::string file = relative_to(file_entry.file(), file_entry.as_string());
    planning::RobotModel model;
    try {
      model = load_robot_model(file);
    } catch (const ConfigError& err) {
      // A problem of the model file as a whole (missing, a directory, too big) names this entry.
      if (err.file() != file || err.line() != 0 || !err.entry().empty()) throw;
      file_entry.fail("model file '" + file + "' " + (err.message() == "no such file" ? "does not exist" : err.message()));
    }
    if (item.is_map())
      if (auto motion = item.find("motion")) override_motion(*motion, model.motion);
    if (s.models.count(model.name)) item.fail("model '" + model.name + "' is listed twice");
    s.models.emplace(model.name, std::move(model));
  }
}

void read_robots(const Entry& e, Scenario& s, std::set<std::string>& names) {
  for (const Entry& item : e.items()) {
    item.only_keys({"name", "model", "start", "yaw", "battery", "base"});
    RobotSpec r;
    r.name = item.at("name").name();
    if (!names.insert(r.name).second) item.at("name").fail("the name '" + r.name + "' is used twice");
    r.model = item.at("model").as_string();
    if (!s.models.count(r.model)) {
      std::string known;
      for (const auto& [name, m] : s.models) known += (known.empty() ? "" : ", ") + name;
      item.at("model").fail("unknown model '" + r.model + "' (models listed: " + (known.empty() ? "none" : known) + ")");
    }
    r.start = read_position(item.at("start"));
    if (auto yaw = item.find("yaw")) r.yaw = yaw->in_range(-2 * std::numbers::pi, 2 * std::numbers::pi);
    if (auto b = item.find("battery")) r.battery = b->in_range(0, 100);
    if (auto base = item.find("base")) r.base = read_position(*base);
    s.robots.push_back(std::move(r));
  }
  if (s.robots.empty()) e.fail("a scenario needs at least one robot");
}

std::vector<SpotDecl> default_spots() {
  // The original's spots around a station at P: P (ugv), P + (1, 0, 0) (uav), P - (1, 0, 0) (ugv).
  using planning::Category;
  return {SpotDecl{{"Spot1", {}, {Category::ugv}, {}, 0}, std::nullopt, {0, 0, 0}},
          SpotDecl{{"Spot2", {}, {Category::uav}, {}, 0}, std::nullopt, {1, 0, 0}},
          SpotDecl{{"Spot3", {}, {Category::ugv}, {}, 0}, std::nullopt, {-1, 0, 0}}};
}

void read_stations(const Entry& e, Scenario& s, std::set<std::string>& names) {
  for (const Entry& item : e.items()) {
    item.only_keys({"name", "position", "fixed_cost", "spots"});
    StationSpec st;
    st.name = item.at("name").name();
    if (!names.insert(st.name).second) item.at("name").fail("the name '" + st.name + "' is used twice");
    st.position = read_position(item.at("position"));
    if (auto c = item.find("fixed_cost")) st.fixed_cost = c->in_range(0, 1e6);
    if (auto spots = item.find("spots")) {
      std::set<std::string> spot_names;
      const auto spot_items = spots->items();
      if (spot_items.size() > limits::max_spots)
        spots->fail("more than " + std::to_string(limits::max_spots) + " spots; that is the limit");
      for (const Entry& sp : spot_items) {
        sp.only_keys({"name", "offset", "position", "categories", "models", "max_rate"});
        SpotDecl d;
        d.spec.name = sp.at("name").name();
        if (!spot_names.insert(d.spec.name).second) sp.at("name").fail("spot '" + d.spec.name + "' is declared twice");
        if (sp.has("offset") && sp.has("position")) sp.fail("give either offset or position, not both");
        if (auto off = sp.find("offset")) {
          const auto xyz = off->as_doubles();
          if (xyz.size() < 2 || xyz.size() > 3) off->fail("an offset is [dx, dy] or [dx, dy, dz] in metres");
          for (const Entry& c : off->items()) c.in_range(-limits::max_coordinate, limits::max_coordinate);
          d.offset = {xyz[0], xyz[1], xyz.size() == 3 ? xyz[2] : 0.0};
        }
        if (auto at = sp.find("position")) d.at = read_position(*at);
        d.spec.categories = read_categories(sp.at("categories"));
        if (auto m = sp.find("models")) d.spec.models = m->as_strings();
        if (auto r = sp.find("max_rate")) d.spec.max_rate = r->in_range(0.001, 100);
        st.spots.push_back(std::move(d));
      }
      if (st.spots.empty()) spots->fail("a station needs at least one spot (or omit spots for the default three)");
    } else {
      st.spots = default_spots();
    }
    s.stations.push_back(std::move(st));
  }
}

std::string mission_id(std::size_t index, std::size_t total) {
  const std::size_t width = std::max<std::size_t>(2, std::to_string(total).size());
  std::string n = std::to_string(index + 1);
  return "M" + std::string(width - std::min(width, n.size()), '0') + n;
}

// The fleet as missions are checked against it: the models that robots have, and robots by name.
struct Fleet {
  std::set<std::string> models;                                    // of at least one robot
  std::unordered_map<std::string, const RobotSpec*> robots;
  explicit Fleet(const Scenario& s) {
    for (const auto& r : s.robots) {
      models.insert(r.model);
      robots.emplace(r.name, &r);
    }
  }
};

void check_task_is_doable(const Entry& item, const MissionSpec& m, const Scenario& s, const Fleet& fleet) {
  bool able = false;
  for (const auto& name : fleet.models) {
    const auto& model = s.models.at(name);
    if (!model.can_do(m.task)) continue;
    if (!m.categories.empty() &&
        std::find(m.categories.begin(), m.categories.end(), model.category) == m.categories.end())
      continue;
    if (!m.models.empty() && std::find(m.models.begin(), m.models.end(), model.name) == m.models.end()) continue;
    const std::size_t needed = planning::goals_needed(model, model.tasks.at(m.task));
    if (needed != m.goals.size())
      item.at("goals").fail("task '" + m.task + "' needs " + std::to_string(needed) + " goal(s) for model '" +
                            model.name + "', got " + std::to_string(m.goals.size()));
    able = true;
  }
  if (!able) {
    std::string models;
    for (const auto& [name, model] : s.models) models += (models.empty() ? "" : ", ") + name;
    item.at("task").fail("no robot in this scenario can do task '" + m.task + "' within the mission's filters (models: " +
                         models + ")");
  }
  if (!m.assign.empty()) {
    auto robot = fleet.robots.find(m.assign);
    if (robot == fleet.robots.end()) item.at("assign").fail("no robot named '" + m.assign + "'");
    if (!s.models.at(robot->second->model).can_do(m.task))
      item.at("assign").fail("robot '" + m.assign + "' (model " + robot->second->model + ") cannot do task '" + m.task + "'");
  }
}

std::string counted(std::size_t n, const char* noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

// The memory a run of this many robots, stations and missions will need, before any mission is built.
void check_memory(const Entry& missions, Scenario& s, std::size_t total, long long rounds, std::size_t listed) {
  RunCounts counts{s.robots.size(), s.stations.size(), 0, total};
  for (const auto& st : s.stations) counts.spots += st.spots.size();
  const MemoryEstimate estimate = estimate_memory(counts);
  s.memory_estimate = estimate.bytes;
  s.memory_detail = estimate.detail;
  if (const std::string problem = memory_problem(estimate, input::machine_memory()); !problem.empty())
    missions.fail(std::to_string(listed) + " missions" +
                  (rounds > 1 ? " in " + std::to_string(rounds) + " rounds make " + std::to_string(total) : std::string{}) +
                  " with " + counted(counts.robots, "robot") + " and " + counted(counts.stations, "station") + ": " +
                  problem);
}

void read_missions(const Entry& e, long long rounds, Scenario& s, const std::set<std::string>& agents) {
  const auto items = e.items();
  if (items.empty()) e.fail("a scenario needs at least one mission");
  const std::size_t total = items.size() * static_cast<std::size_t>(rounds);
  check_memory(e, s, total, rounds, items.size());
  std::set<std::string> ids;
  const Fleet fleet(s);
  s.missions.reserve(total);
  for (long long round = 0; round < rounds; ++round) {
    for (const Entry& item : items) {
      item.only_keys({"id", "task", "goals", "deadline", "at", "owner", "categories", "models", "assign", "emergency",
                      "expires_at"});
      MissionSpec m;
      m.entry = item.path();
      m.line = item.line();
      m.task = item.at("task").as_string();
      if (auto g = item.find("goals"))
        for (const Entry& goal : (g->is_scalar() ? std::vector<Entry>{*g} : g->items())) m.goals.push_back(read_position(goal));
      m.deadline = item.at("deadline").duration();
      if (auto at = item.find("at")) m.offer_at = at->instant();
      m.owner = item.at("owner").as_string();
      if (!agents.count(m.owner)) item.at("owner").fail("no station or robot named '" + m.owner + "' to offer it");
      if (auto c = item.find("categories")) m.categories = read_categories(*c);
      if (auto models = item.find("models")) {
        m.models = models->as_strings();
        for (const auto& name : m.models)
          if (!s.models.count(name)) models->fail("unknown model '" + name + "'");
      }
      m.assign = item.get("assign", "");
      m.emergency = item.get_bool("emergency", false);
      if (m.emergency && m.assign.empty()) item.at("emergency").fail("an emergency names the robot it goes to (assign)");
      if (auto x = item.find("expires_at")) {
        m.expires_at = x->instant();
        if (m.expires_at <= m.offer_at) x->fail("must be later than the offer time 'at'");
      }
      if (auto id = item.find("id")) m.id = rounds > 1 ? id->name() + "-" + std::to_string(round + 1) : id->name();
      else m.id = mission_id(s.missions.size(), total);
      if (!ids.insert(m.id).second) item.fail("mission id '" + m.id + "' is used twice");
      check_task_is_doable(item, m, s, fleet);
      s.missions.push_back(std::move(m));
    }
  }
}

void read_auction(const Entry& e, AuctionParams& a) {
  e.only_keys({"bid_window", "award_window", "reoffer_interval", "alpha", "allocator", "max_reallocations",
               "watchdog_grace", "bid_latency", "battery_reserve", "aging", "scarcity", "expires_after", "offer_to", "queue",
               "close_when_answered", "estimates", "unallocated_wait"});
  if (auto v = e.find("bid_window")) a.bid_window = v->duration();
  if (auto v = e.find("award_window")) a.award_window = v->duration();
  if (auto v = e.find("reoffer_interval")) a.reoffer_interval = v->duration();
  if (auto v = e.find("alpha")) a.alpha = v->in_range(0, 1);
  if (auto v = e.find("allocator")) {
    a.allocator = v->as_string();
    const auto names = planning::allocator_names();
    if (std::find(names.begin(), names.end(), a.allocator) == names.end())
    {
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      v->fail("unknown allocator '" + a.allocator + "' (known: " + known + ")");
    }
  }
  if (auto v = e.find("offer_to"); v && !(v->is_scalar() && v->as_string() == "auto"))
    a.offer_to = static_cast<std::uint32_t>(v->in_range(0, 1000000));
  if (auto v = e.find("queue")) a.queue = static_cast<int>(v->in_range(1, 100));
  if (auto v = e.find("close_when_answered")) a.close_when_answered = v->as_bool();
  if (auto v = e.find("estimates")) {
    const auto name = v->as_string();
    if (name != "thesis" && name != "calibrated") v->fail("unknown estimates '" + name + "' (known: thesis, calibrated)");
    a.calibrated_estimates = name == "calibrated";
  }
  if (auto v = e.find("max_reallocations")) a.max_reallocations = static_cast<int>(v->in_range(0, 1000));
  if (auto v = e.find("watchdog_grace")) a.watchdog_grace = v->instant();
  if (auto v = e.find("unallocated_wait")) a.unallocated_wait = v->instant();
  if (auto v = e.find("bid_latency")) {
    const auto range = v->as_doubles();
    if (range.size() != 2 || range[0] < 0 || range[1] < range[0]) v->fail("expected [min, max] seconds with 0 <= min <= max");
    if (range[1] >= a.bid_window) v->fail("the latency must stay below the bid window");
    a.bid_latency_min = range[0];
    a.bid_latency_max = range[1];
  }
  if (auto v = e.find("battery_reserve")) a.battery_reserve = v->in_range(0, 100);
  if (auto v = e.find("aging")) a.aging = v->in_range(0, 1e3);
  if (auto v = e.find("scarcity")) a.scarcity = v->in_range(0, 1e3);
  if (auto v = e.find("expires_after")) a.expires_after = v->duration();
}

void read_battery(const Entry& e, BatteryParams& b) {
  e.only_keys({"check_period", "low_threshold", "charge_bid_window", "charge_award_window", "arrival_margin",
               "charge_tick"});
  if (auto v = e.find("check_period")) b.check_period = v->duration();
  if (auto v = e.find("low_threshold")) b.low_threshold = v->in_range(0, 100);
  if (auto v = e.find("charge_bid_window")) b.charge_bid_window = v->duration();
  if (auto v = e.find("charge_award_window")) b.charge_award_window = v->duration();
  if (auto v = e.find("arrival_margin")) b.arrival_margin = v->instant();
  if (auto v = e.find("charge_tick")) b.charge_tick = v->duration();
}

// A run's timers must not fire more than limits::max_event_rate times per simulated second.
void check_event_rate(const Scenario& s, const Sections& sections) {
  const auto load = timer_load(s);
  const double total = total_rate(load);
  if (total <= limits::max_event_rate) return;
  const TimerLoad& top = load.front();
  char text[512];
  const double others = total - top.rate;
  if (top.period > 0 && others < limits::max_event_rate)
    std::snprintf(text, sizeof text,
                  "the run's timers would fire %.3g times per simulated second (mostly %s: %.3g), more than the limit "
                  "of %.3g; lengthen %s (to at least %.3g s here)",
                  total, top.what.c_str(), top.rate, limits::max_event_rate, top.entry.c_str(),
                  top.period * top.rate / (limits::max_event_rate - others));
  else
    std::snprintf(text, sizeof text,
                  "the run's timers would fire %.3g times per simulated second (mostly %s: %.3g), more than the limit "
                  "of %.3g; lengthen %s",
                  total, top.what.c_str(), top.rate, limits::max_event_rate, top.entry.c_str());
  // The error names the parameter that dominates if the file sets it.
  const auto dot = top.entry.find('.');
  if (auto section = sections.find(top.entry.substr(0, dot)); section != sections.end())
    if (auto value = section->second.find(top.entry.substr(dot + 1))) value->fail(text);
  throw ConfigError(s.file, 0, top.entry, text);
}

// auction.offer_to when a file does not set it: every robot of a small fleet, the k best of a large one.
std::uint32_t offer_rule(std::size_t robots) {
  return robots <= AuctionParams::auto_broadcast_fleet ? 0 : AuctionParams::auto_offer_to;
}

// Keeps the first `robot_count` robots of the list.
void keep_first_robots(const Entry& count, Scenario& s, std::set<std::string>& agents) {
  const long long n = count.as_int();
  if (n < 1 || n > static_cast<long long>(s.robots.size()))
    count.fail("must be between 1 and the " + std::to_string(s.robots.size()) + " robots listed (got " +
               std::to_string(n) + ")");
  for (std::size_t i = static_cast<std::size_t>(n); i < s.robots.size(); ++i) agents.erase(s.robots[i].name);
  s.robots.resize(static_cast<std::size_t>(n));
}

} // namespace

Scenario load_scenario(const std::string& file, const ParameterSettings& settings) {
  Sections sections;
  std::vector<Layer> layers;
  std::set<std::string> visiting;
  read_layers(file, sections, layers, visiting);
  std::vector<Parameter> parameters;
  std::map<std::string, std::set<std::string>> references;  // of each section, before substitution
  {
    auto declared = sections.find("parameters");
    parameters = resolve_parameters(declared == sections.end() ? std::vector<ParameterDecl>{} : read_parameters(declared->second),
                                    settings, file);
    std::set<std::string> used;
    for (const auto& [name, entry] : sections)
      if (name != "parameters") {
        references[name] = referenced_parameters(entry);
        substitute_parameters(entry, parameters, used);
      }
    mark_parameters_in_effect(parameters, used);
  }
  auto section = [&](const char* key) -> std::optional<Entry> {
    auto it = sections.find(key);
    return it == sections.end() ? std::nullopt : std::optional<Entry>{it->second};
  };
  auto required = [&](const char* key) -> Entry {
    if (auto e = section(key)) return *e;
    throw ConfigError(file, 0, "", std::string{"missing required key '"} + key + "'");
  };

  Scenario s;
  s.file = file;
  s.warnings = unused_parameter_warnings(parameters, layers, sections);
  s.parameters = std::move(parameters);
  if (auto name = section("name")) {
    s.name = name->as_string();
    if (auto why = unsafe_scenario_name(s.name)) name->fail(*why);
  } else {
    s.name = scenario_name_from(file);
  }
  if (auto seed = section("seed")) {
    const long long v = seed->as_int();
    if (v < 0) seed->fail("must be >= 0");
    s.seed = static_cast<std::uint64_t>(v);
  }
  if (auto w = section("world")) read_world(*w, s);
  if (auto p = section("positions"))
    for (const auto& [name, e] : p->members()) {
      PositionRef ref = read_position(e);
      if (!ref.resolved) e.fail("a declared position needs coordinates [x, y] or [x, y, z]");
      s.positions[name] = ref.value;
    }
  read_models(required("models"), s);
  std::set<std::string> agents;
  read_robots(required("robots"), s, agents);
  const std::size_t robots_listed = s.robots.size();
  if (auto count = section("robot_count")) keep_first_robots(*count, s, agents);
  if (auto st = section("stations")) read_stations(*st, s, agents);
  long long rounds = 1;
  if (auto r = section("mission_rounds")) {
    rounds = r->as_int();
    if (rounds < 1 || rounds > limits::max_mission_rounds)
      r->fail("must be between 1 and " + std::to_string(limits::max_mission_rounds));
  }
  read_missions(required("missions"), rounds, s, agents);
  for (auto& w : override_warnings(sections, references, s.parameters, robots_listed,
                                   static_cast<long long>(s.robots.size()), s.missions.size() / static_cast<std::size_t>(rounds),
                                   rounds))
    s.warnings.push_back(std::move(w));
  s.auction.offer_to = offer_rule(s.robots.size());
  if (auto a = section("auction")) read_auction(*a, s.auction);
  if (auto b = section("battery")) read_battery(*b, s.battery);
  if (auto n = section("noise")) {
    n->only_keys({"speed", "duration"});
    if (auto v = n->find("speed")) s.noise.speed = v->in_range(0, 0.9);
    if (auto v = n->find("duration")) s.noise.duration = v->in_range(0, 0.9);
  }
  if (auto st = section("status")) {
    st->only_keys({"period"});
    if (auto v = st->find("period")) s.status_period = v->duration();
  }
  if (auto ph = section("physics")) {
    ph->only_keys({"rate_hz"});
    if (auto v = ph->find("rate_hz")) s.control_rate = v->in_range(20, 1000);
  }
  if (auto f = section("faults")) read_faults(*f, s);
  if (auto sv = section("supervision")) read_supervision(*sv, s);
  check_fault_targets(s);
  if (auto run = section("run")) {
    run->only_keys({"max_time"});
    if (auto v = run->find("max_time")) s.max_time = v->duration();
  }
  if (auto r = section("references")) s.references = read_references(*r, s.parameters);
  check_event_rate(s, sections);
  return s;
}

namespace {

void resolve(PositionRef& ref, const std::string& file, const Scenario& s,
             const std::map<std::string, planning::Position>& world) {
  if (ref.resolved) return;
  if (auto it = s.positions.find(ref.name); it != s.positions.end()) ref.value = it->second;
  else if (auto w = world.find(ref.name); w != world.end()) ref.value = w->second;
  else {
    std::set<std::string> known;
    for (const auto& [name, p] : s.positions) known.insert(name);
    for (const auto& [name, p] : world) known.insert(name);
    std::string list;
    for (const auto& name : known) list += (list.empty() ? "" : ", ") + name;
    throw ConfigError(file, ref.line, ref.entry,
                      "unknown position '" + ref.name + "' (known: " + (list.empty() ? "none" : list) + ")");
  }
  ref.resolved = true;
}

} // namespace

void resolve_positions(Scenario& s, const std::map<std::string, planning::Position>& world) {
  for (auto& r : s.robots) {
    resolve(r.start, s.file, s, world);
    if (r.base) resolve(*r.base, s.file, s, world);
  }
  for (auto& st : s.stations) {
    resolve(st.position, s.file, s, world);
    for (auto& spot : st.spots) {
      if (spot.at) {
        resolve(*spot.at, s.file, s, world);
        spot.spec.position = spot.at->value;
      } else {
        const auto& p = st.position.value;
        spot.spec.position = {p.x + spot.offset.x, p.y + spot.offset.y, p.z + spot.offset.z};
      }
    }
  }
  for (auto& m : s.missions)
    for (auto& g : m.goals) resolve(g, s.file, s, world);
}

} // namespace hemuro::config
