#include "config/model_file.hpp"

#include "config/limits.hpp"
#include "config/yaml_entry.hpp"
#include "planning/decomposition.hpp"

#include <cmath>
#include <filesystem>

namespace hemuro::config {

namespace {

using planning::ActionKind;

const char* const drives[] = {"unicycle", "differential", "skid_steer", "quadrotor"};

// At least three corners [x, y] of a polygon with some area, each within 100 m of the robot's origin.
std::vector<std::array<double, 2>> read_footprint(const Entry& e) {
  if (!e.is_sequence()) e.fail("a footprint is a list of corners [x, y] in metres, x forward and y to the left");
  std::vector<std::array<double, 2>> corners;
  for (const Entry& corner : e.items()) {
    if (!corner.is_sequence() || corner.items().size() != 2) corner.fail("a footprint corner is [x, y] in metres");
    const auto xy = corner.items();
    corners.push_back({xy[0].in_range(-100, 100), xy[1].in_range(-100, 100)});
    if (corners.size() > limits::max_footprint_corners)
      corner.fail("a footprint has at most " + std::to_string(limits::max_footprint_corners) + " corners");
  }
  double area = 0.0; // twice the signed area of the corners in order, enough to tell a polygon from a line
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const auto& a = corners[i];
    const auto& b = corners[(i + 1) % corners.size()];
    area += a[0] * b[1] - b[0] * a[1];
  }
  if (corners.size() < 3 || std::abs(area) < 1e-6)
    e.fail("a footprint needs at least three corners that enclose an area");
  return corners;
}

planning::MotionSpec read_motion(const Entry& e, planning::Category category) {
  e.only_keys({"drive", "max_speed", "max_accel", "max_yaw_rate", "arrival_tolerance", "radius", "footprint",
               "height", "climb_rate", "cruise_altitude"});
  planning::MotionSpec m;
  if (auto d = e.find("drive")) {
    m.drive = d->as_string();
    bool known = false;
    for (const char* k : drives) known = known || m.drive == k;
    if (!known) d->fail("unknown drive '" + m.drive + "' (known: unicycle, differential, skid_steer, quadrotor)");
    if ((m.drive == "quadrotor") != (category == planning::Category::uav))
      d->fail("drive '" + m.drive + "' does not fit category " + std::string{to_string(category)});
  } else if (category == planning::Category::uav) {
    m.drive = "quadrotor";
  }
  if (auto v = e.find("max_speed")) m.max_speed = v->in_range(0.001, 100);
  if (auto v = e.find("max_accel")) m.max_accel = v->in_range(0.001, 1000);
  if (auto v = e.find("max_yaw_rate")) m.max_yaw_rate = v->in_range(0.001, 100);
  if (auto v = e.find("arrival_tolerance")) m.arrival_tolerance = v->in_range(0.001, 100);
  m.radius = 0.0;  // 0: from the URDF's footprint, else the default
  if (auto v = e.find("radius")) m.radius = v->in_range(0.001, 100);
  if (auto f = e.find("footprint")) {
    if (m.radius > 0) f->fail("give either radius (a circle) or footprint (a polygon), not both");
    m.footprint = read_footprint(*f);
  }
  m.height = 0.0;  // 0: from the URDF's extent, else the default
  if (auto v = e.find("height")) m.height = v->in_range(0.001, 100);
  if (auto v = e.find("climb_rate")) m.climb_rate = v->in_range(0.001, 100);
  if (auto v = e.find("cruise_altitude")) m.cruise_altitude = v->in_range(0.01, 1e4);
  return m;
}

planning::BatterySpec read_battery(const Entry& e) {
  e.only_keys({"capacity", "charge_rate", "airborne_drain", "drive_drain_per_m", "drive_drain_per_s"});
  planning::BatterySpec b;
  if (auto v = e.find("capacity")) b.capacity = v->in_range(0.001, 1e6);
  if (auto v = e.find("charge_rate")) b.charge_rate = v->in_range(0.001, 100);
  if (auto v = e.find("airborne_drain")) b.airborne_drain = v->in_range(0, 100);
  if (auto v = e.find("drive_drain_per_m")) b.drive_drain_per_m = v->in_range(0, 100);
  if (auto v = e.find("drive_drain_per_s")) b.drive_drain_per_s = v->in_range(0, 100);
  return b;
}

planning::AtomicTaskSpec read_atomic(const std::string& name, const Entry& e) {
  e.only_keys({"action", "cost", "duration", "cost_per_m", "estimate_speed", "altitude", "message"});
  planning::AtomicTaskSpec s;
  s.name = name;
  const Entry action = e.at("action");
  auto kind = planning::parse_action(action.as_string());
  if (!kind)
    action.fail("unknown action '" + action.as_string() +
                "' (known: drive, drive_home, fly, fly_home, take_off, land, arm, disarm, timed, charge)");
  s.action = *kind;
  if (auto v = e.find("cost")) s.cost = v->in_range(0, 100);
  if (auto v = e.find("duration")) s.duration = v->in_range(0, limits::max_seconds);
  if (auto v = e.find("cost_per_m")) s.cost_per_m = v->in_range(0, 100);
  if (auto v = e.find("estimate_speed")) s.estimate_speed = v->in_range(0.001, 100);
  if (auto v = e.find("altitude")) s.altitude = v->in_range(0.01, 1e4);
  s.message = e.get("message", "");
  if (planning::is_travel(s.action) && s.estimate_speed <= 0)
    e.fail("a " + std::string{to_string(s.action)} + " task needs estimate_speed (m/s) for its time estimates");
  return s;
}

// Appends the steps of `list`, its repeats expanded, failing before `steps` would pass limits::max_steps.
void append_steps(const Entry& list, std::vector<std::string>& steps) {
  const auto too_many = [](const Entry& at, std::size_t n) {
    at.fail("the task has " + std::to_string(n) + " steps with its repeats, more than the limit of " +
            std::to_string(limits::max_steps));
  };
  for (const Entry& item : list.items()) {
    if (item.is_scalar()) {
      if (steps.size() + 1 > limits::max_steps) too_many(item, steps.size() + 1);
      steps.push_back(item.as_string());
      continue;
    }
    item.only_keys({"repeat", "steps"});
    const long long times = item.at("repeat").as_int();
    if (times < 1 || times > limits::max_repeat)
      item.at("repeat").fail("must be between 1 and " + std::to_string(limits::max_repeat));
    std::vector<std::string> group;
    append_steps(item.at("steps"), group);
    const std::size_t total = steps.size() + group.size() * static_cast<std::size_t>(times);
    if (total > limits::max_steps) too_many(item, total);
    for (long long i = 0; i < times; ++i) steps.insert(steps.end(), group.begin(), group.end());
  }
}

planning::DecompositionSpec read_task(const std::string& name, const Entry& e) {
  planning::DecompositionSpec spec;
  spec.task = name;
  if (e.is_sequence()) {
    append_steps(e, spec.steps);
  } else {
    e.only_keys({"steps", "starts_airborne", "internal"});
    append_steps(e.at("steps"), spec.steps);
    spec.starts_airborne = e.get_bool("starts_airborne", false);
    spec.internal = e.get_bool("internal", false);
  }
  return spec;
}

} // namespace

planning::RobotModel load_robot_model(const std::string& file) {
  const Entry root = Entry::load_file(file);
  root.only_keys({"model", "category", "description", "urdf", "urdf_args", "package_paths", "motion", "battery",
                  "atomic_tasks", "tasks"});
  planning::RobotModel model;
  model.source_file = file;
  model.name = root.at("model").name();
  const Entry cat = root.at("category");
  auto category = planning::parse_category(cat.as_string());
  if (!category) cat.fail("unknown category '" + cat.as_string() + "' (known: ugv, uav)");
  model.category = *category;
  if (auto urdf = root.find("urdf")) {
    std::filesystem::path p = urdf->as_string();
    if (p.is_relative()) p = std::filesystem::path(file).parent_path() / p;
    model.urdf = p.lexically_normal().string();
  }
  if (auto args = root.find("urdf_args")) {
    if (!root.has("urdf")) args->fail("xacro arguments need a urdf to pass them to");
    if (!args->is_map()) args->fail("expected a map of the xacro's arguments: {name: value, ...}");
    for (const auto& [name, value] : args->members()) {
      if (!value.is_scalar()) value.fail("an argument's value is text, a number or a bool");
      model.urdf_args[name] = value.as_string();
    }
  }
  if (auto paths = root.find("package_paths"))
    for (const Entry& e : paths->items()) {
      std::filesystem::path p = e.as_string();
      if (p.is_relative()) p = std::filesystem::path(file).parent_path() / p;
      model.package_paths.push_back(p.lexically_normal().string());
    }
  if (auto m = root.find("motion")) model.motion = read_motion(*m, model.category);
  else model.motion = read_motion(Entry{YAML::Node(YAML::NodeType::Map), file, "motion"}, model.category);
  if (auto b = root.find("battery")) model.battery = read_battery(*b);
  for (const auto& [name, e] : root.at("atomic_tasks").members()) model.atomic_tasks[name] = read_atomic(name, e);
  const Entry tasks = root.at("tasks");
  for (const auto& [name, e] : tasks.members()) {
    planning::DecompositionSpec spec = read_task(name, e);
    if (auto why = planning::check_consistency(model, spec)) e.fail(*why);
    model.tasks[name] = std::move(spec);
  }
  if (model.tasks.empty()) tasks.fail("a model must declare at least one task");
  return model;
}

} // namespace hemuro::config
