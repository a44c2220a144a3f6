#include "runtime/work_check.hpp"

#include "physics/free_space.hpp"
#include "planning/charging.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <utility>

namespace hemuro::runtime {

namespace {

using config::PositionRef;

physics::Vec3 vec(const planning::Position& p) { return {p.x, p.y, p.z}; }

std::string place(const std::string& name, const planning::Position& p) {
  const std::string at = fmt::format("({:.2f}, {:.2f})", p.x, p.y);
  return name.empty() ? at : "'" + name + "' at " + at;
}

std::string joined(const std::vector<std::string>& items, const char* separator = ", ") {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : separator) + i;
  return out;
}

class WorkCheck {
public:
  explicit WorkCheck(const PreparedRun& run) : run_(run), s_(run.scenario), grid_(plans_on_the_grid(run)) {}

  std::vector<WorkProblem> problems() {
    for (const auto& r : s_.robots) check_robot(r);
    for (const auto& st : s_.stations)
      for (const auto& spot : st.spots) check_spot(st, spot);
    check_missions();
    return std::move(problems_);
  }

private:
  const planning::RobotModel& model(const std::string& name) const { return *run_.models.at(name); }
  bool flies(const std::string& model_name) const { return run_.bodies.at(model_name).drive == physics::DriveKind::quadrotor; }

  void fail(const PositionRef& ref, const std::string& message) {
    problems_.push_back({config::ConfigError(s_.file, ref.line, ref.entry, message), ref.value});
  }

  // Why `p` lies outside the world, or "".
  std::string outside(const planning::Position& p) const {
    const auto& extent = run_.world->extent;
    if (extent.isEmpty()) return "";
    const double pad = physics::SlabSpec{}.padding;
    if (p.x >= extent.min().x() - pad && p.x <= extent.max().x() + pad && p.y >= extent.min().y() - pad &&
        p.y <= extent.max().y() + pad)
      return "";
    return fmt::format("lies outside the world, whose geometry spans x {:.2f}..{:.2f}, y {:.2f}..{:.2f} m",
                       extent.min().x(), extent.max().x(), extent.min().y(), extent.max().y());
  }

  const physics::GroundFreeSpace& free_space(const config::RobotSpec& robot) {
    const auto key = std::make_pair(robot.model, robot.start.value.z);
    auto& space = spaces_[key];
    if (!space) space = physics::ground_free_space(run_.compiled, run_.bodies.at(robot.model), robot.start.value.z);
    return *space;
  }

  // Why `robot` cannot reach `goal` from its start, or "".
  std::string route_problem(const config::RobotSpec& robot, const planning::Position& goal) {
    if (!grid_ || flies(robot.model)) return "";
    return free_space(robot).route_problem(vec(robot.start.value), vec(goal));
  }

  // Why none of `robots` reaches `goal`: each model with its robots and the first one's reason; "" when one does.
  std::string unreachable(const std::vector<const config::RobotSpec*>& robots, const planning::Position& goal) {
    std::vector<std::string> models;
    std::map<std::string, std::pair<std::vector<std::string>, std::string>> tried;  // model -> robots, reason
    for (const auto* r : robots) {
      const std::string why = route_problem(*r, goal);
      if (why.empty()) return "";
      auto& [names, reason] = tried[r->model];
      if (names.empty()) models.push_back(r->model);
      names.push_back(r->name);
      if (reason.empty()) reason = why;
    }
    std::vector<std::string> lines;
    for (const auto& m : models) lines.push_back(m + " (" + joined(tried[m].first) + "): " + tried[m].second);
    return joined(lines, "; ");
  }

  void check_robot(const config::RobotSpec& r) {
    const std::string who = "robot '" + r.name + "' (" + r.model + ") starts at " + place(r.start.name, r.start.value);
    if (const auto why = outside(r.start.value); !why.empty()) return fail(r.start, who + ": " + why);
    if (grid_ && !flies(r.model) && free_space(r).region_of(vec(r.start.value)) < 0)
      return fail(r.start, fmt::format("{}, where its footprint does not fit: closer than {:.2f} m to the geometry, with no "
                              "free cell within reach",
                              who, free_space(r).raster().clearance));
    if (r.base) check_place(*r.base, "base", " of robot '" + r.name + "'", {&r}, "the robot never");
  }

  void check_spot(const config::StationSpec& st, const config::SpotDecl& spot) {
    std::vector<const config::RobotSpec*> charged;
    for (const auto& r : s_.robots) {
      const auto& m = model(r.model);
      if (planning::spot_accepts(spot.spec, m.category, m.name)) charged.push_back(&r);
    }
    if (charged.empty()) return;
    PositionRef ref = spot.at ? *spot.at : st.position;
    if (!spot.at) ref.name.clear();
    ref.value = spot.spec.position;
    check_place(ref, "charging spot " + st.name + "/" + spot.spec.name, "", charged, "no robot it charges");
  }

  // `ref` inside the world and reached by one of `robots`; `what` names the place, `of` what it belongs to,
  // `who` the robots in the message.
  void check_place(const PositionRef& ref, const std::string& what, const std::string& of,
                   const std::vector<const config::RobotSpec*>& robots, const std::string& who) {
    const std::string at = what + " " + place(ref.name, ref.value) + of;
    if (const auto why = outside(ref.value); !why.empty()) return fail(ref, at + ": " + why);
    if (const auto why = unreachable(robots, ref.value); !why.empty()) fail(ref, at + ": " + who + " reaches it: " + why);
  }

  // The robots that may do mission `m`: of a model able to do its task, within its filters.
  std::vector<const config::RobotSpec*> able(const config::MissionSpec& m) const {
    std::vector<const config::RobotSpec*> out;
    for (const auto& r : s_.robots) {
      const auto& rm = model(r.model);
      if (!rm.can_do(m.task) || (!m.assign.empty() && m.assign != r.name)) continue;
      if (!m.categories.empty() && std::find(m.categories.begin(), m.categories.end(), rm.category) == m.categories.end())
        continue;
      if (!m.models.empty() && std::find(m.models.begin(), m.models.end(), rm.name) == m.models.end()) continue;
      out.push_back(&r);
    }
    return out;
  }

  // Each declared goal once, however many rounds repeat its mission.
  void check_missions() {
    std::vector<std::string> order;
    std::map<std::string, std::vector<std::string>> ids;  // goal entry -> the missions that have it
    std::map<std::string, std::pair<const config::MissionSpec*, std::size_t>> goal;
    for (const auto& m : s_.missions)
      for (std::size_t g = 0; g < m.goals.size(); ++g) {
        const auto& ref = m.goals[g];
        if (!goal.count(ref.entry)) {
          order.push_back(ref.entry);
          goal[ref.entry] = {&m, g};
        }
        ids[ref.entry].push_back(m.id);
      }
    for (const auto& entry : order) {
      const auto& [m, g] = goal[entry];
      const auto robots = able(*m);
      if (robots.empty()) continue;  // the scenario's own check names a task nobody can do
      const auto& all = ids[entry];
      std::string missions = all.size() == 1 ? "mission " + all[0] : "missions " + all[0];
      for (std::size_t i = 1; i < std::min<std::size_t>(all.size(), 3); ++i) missions += ", " + all[i];
      if (all.size() > 3) missions += fmt::format(" and {} more", all.size() - 3);
      check_place(m->goals[g], fmt::format("goal {}", g + 1), " of " + missions + " (" + m->task + ")", robots,
                  "no robot that can do " + m->task);
    }
  }

  const PreparedRun& run_;
  const config::Scenario& s_;
  bool grid_;
  std::map<std::pair<std::string, double>, std::shared_ptr<const physics::GroundFreeSpace>> spaces_;
  std::vector<WorkProblem> problems_;
};

} // namespace

std::vector<WorkProblem> check_work(const PreparedRun& run) { return WorkCheck(run).problems(); }

bool plans_on_the_grid(const PreparedRun& run) {
  return run.backend == "bullet" || (run.backend == "ros" && run.scenario.world.kind == "sdf");
}

} // namespace hemuro::runtime
