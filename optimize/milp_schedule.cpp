#include "optimize/milp_schedule.hpp"

#include <glpk.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace hemuro::optimize {
namespace {

using planning::ScheduleProblem;
using planning::SolvedSchedule;

struct Search {
  const ScheduleProblem* problem = nullptr;
  std::vector<double> start;                                // the greedy schedule, by column (index 0 unused)
  double bound = 0.0;                                       // the best proven bound seen
};

void on_search(glp_tree* tree, void* data) {
  auto& s = *static_cast<Search*>(data);
  switch (glp_ios_reason(tree)) {
    case GLP_IHEUR:
      if (!s.start.empty()) {
        glp_ios_heur_sol(tree, s.start.data());
        s.start.clear();  // once
      }
      break;
    case GLP_ISELECT:
    case GLP_IBINGO:
    case GLP_IPREPRO:
    case GLP_IROWGEN:
    case GLP_IBRANCH: {
      const int best = glp_ios_best_node(tree);
      if (best != 0) s.bound = std::max(s.bound, glp_ios_node_bound(tree, best));
      break;
    }
    default: break;
  }
}

// The columns and rows of the program, 1-based as GLPK counts.
struct Program {
  struct Assign { std::size_t robot, mission; };
  struct Approach { std::size_t robot; int from; std::size_t to; double seconds; };  // from -1: the start
  std::vector<Assign> x;            // binaries, columns 2 .. 1 + x.size()
  std::vector<Approach> y;          // continuous in [0, 1], after x
  std::vector<int> charge_column;   // per robot: its charging time column, 0: none
  std::vector<int> visit_column;    // per robot: 1 when it visits a spot at all (binary), 0: no column
  std::vector<std::vector<int>> x_column;  // [robot][mission] column, 0: cannot
  int columns = 1;
};

Program columns_of(const ScheduleProblem& p) {
  Program g;
  g.x_column.assign(p.robots.size(), std::vector<int>(p.missions.size(), 0));
  for (std::size_t r = 0; r < p.robots.size(); ++r)
    for (std::size_t m = 0; m < p.missions.size(); ++m)
      if (p.can(r, m)) g.x.push_back({r, m}), g.x_column[r][m] = ++g.columns;
  g.charge_column.assign(p.robots.size(), 0);
  if (!p.routed()) return g;
  auto usable = [](double s) { return s >= 0.0 && std::isfinite(s); };
  for (std::size_t r = 0; r < p.robots.size(); ++r) {
    const auto& route = p.routing[r];
    for (std::size_t to = 0; to < p.missions.size(); ++to) {
      if (!p.can(r, to)) continue;
      if (usable(route.from_start[to])) g.y.push_back({r, -1, to, route.from_start[to]});
      for (std::size_t from = 0; from < p.missions.size(); ++from)
        if (from != to && p.can(r, from) && usable(route.after[from][to]))
          g.y.push_back({r, static_cast<int>(from), to, route.after[from][to]});
    }
  }
  g.columns += static_cast<int>(g.y.size());
  g.visit_column.assign(p.robots.size(), 0);
  for (std::size_t r = 0; r < p.robots.size(); ++r)
    if (std::isfinite(p.routing[r].drain_allowance) || std::isfinite(p.routing[r].before_last_allowance)) {
      g.charge_column[r] = ++g.columns;
      g.visit_column[r] = ++g.columns;
    }
  return g;
}

class Matrix {
public:
  void add(int row, int column, double value) { ia_.push_back(row), ja_.push_back(column), ar_.push_back(value); }
  void load(glp_prob* lp) { glp_load_matrix(lp, static_cast<int>(ia_.size()) - 1, ia_.data(), ja_.data(), ar_.data()); }

private:
  std::vector<int> ia_{0}, ja_{0};
  std::vector<double> ar_{0.0};
};

// The greedy schedule as a starting point: its assignment, its approaches and charging.
std::vector<double> start_of(const ScheduleProblem& p, const Program& g, const planning::Schedule& greedy) {
  std::vector<double> v(static_cast<std::size_t>(g.columns) + 1, 0.0);
  v[1] = greedy.makespan;
  std::vector<std::vector<std::size_t>> of(p.robots.size());
  for (std::size_t m = 0; m < p.missions.size(); ++m) of[static_cast<std::size_t>(greedy.robot_of[m])].push_back(m);
  std::vector<std::vector<int>> pred_of(p.robots.size(), std::vector<int>(p.missions.size(), -2));
  for (std::size_t r = 0; r < p.robots.size(); ++r) {
    std::vector<int> pred;
    planning::robot_load(p, r, of[r], &pred);
    for (std::size_t i = 0; i < of[r].size(); ++i) {
      v[static_cast<std::size_t>(g.x_column[r][of[r][i]])] = 1.0;
      pred_of[r][of[r][i]] = pred[i];
    }
  }
  std::vector<double> drain(p.robots.size(), 0.0);
  const int first_y = 2 + static_cast<int>(g.x.size());
  for (std::size_t j = 0; j < g.y.size(); ++j) {
    const auto& a = g.y[j];
    if (pred_of[a.robot][a.to] != a.from) continue;
    v[static_cast<std::size_t>(first_y) + j] = 1.0;
    drain[a.robot] += a.seconds * p.routing[a.robot].drain_per_approach_s;
  }
  for (std::size_t r = 0; r < p.robots.size(); ++r) {
    if (!g.charge_column[r]) continue;
    const auto& route = p.routing[r];
    for (std::size_t m : of[r]) drain[r] += route.work_drain[m];
    double beyond = std::isfinite(route.drain_allowance) ? drain[r] - route.drain_allowance : 0.0;
    if (std::isfinite(route.before_last_allowance)) {
      double sure = 0.0;
      for (std::size_t m : of[r]) sure += route.sure_drain[m];
      beyond = std::max(beyond, sure - planning::largest_sure_drain(p, r) - route.before_last_allowance);
    }
    if (beyond > 0.0 && route.charge_rate > 0.0) {
      v[static_cast<std::size_t>(g.charge_column[r])] = beyond / route.charge_rate;
      v[static_cast<std::size_t>(g.visit_column[r])] = 1.0;
    }
  }
  return v;
}

class MilpSolver final : public planning::ScheduleSolver {
public:
  SolvedSchedule solve(const ScheduleProblem& p, double time_limit_s) const override {
    SolvedSchedule out;
    out.best = planning::greedy_schedule(p);
    out.lower_bound = planning::simple_lower_bound(p);
    if (p.missions.empty() || !std::isfinite(out.best.makespan)) {
      out.optimal = p.missions.empty();
      return out;
    }
    glp_prob* lp = glp_create_prob();
    glp_set_obj_dir(lp, GLP_MIN);
    const Program g = columns_of(p);
    Search search;
    search.problem = &p;
    // Column 1: C, the makespan; then x[r][m] = 1 when robot r does mission m; in the routed form
    // y (robot, from, to) = 1 when the robot comes to `to` from `from`, and each robot's charging time.
    glp_add_cols(lp, g.columns);
    glp_set_col_bnds(lp, 1, GLP_LO, out.lower_bound, 0.0);
    glp_set_obj_coef(lp, 1, 1.0);
    for (const auto& a : g.x) glp_set_col_kind(lp, g.x_column[a.robot][a.mission], GLP_BV);
    const int first_y = 2 + static_cast<int>(g.x.size());
    for (int j = 0; j < static_cast<int>(g.y.size()); ++j) glp_set_col_bnds(lp, first_y + j, GLP_DB, 0.0, 1.0);
    for (std::size_t r = 0; r < p.robots.size(); ++r) {
      if (!g.charge_column[r]) continue;
      const auto& route = p.routing[r];
      const bool can_charge = route.charge_rate > 0.0 && std::isfinite(route.station_detour);
      glp_set_col_bnds(lp, g.charge_column[r], can_charge ? GLP_LO : GLP_FX, 0.0, 0.0);
      glp_set_col_kind(lp, g.visit_column[r], GLP_BV);
      if (!can_charge) glp_set_col_bnds(lp, g.visit_column[r], GLP_FX, 0.0, 0.0);
    }

    const int missions = static_cast<int>(p.missions.size()), robots = static_cast<int>(p.robots.size());
    int rows = 0;
    auto add_row = [&](int type, double lo, double up) {
      glp_add_rows(lp, 1);
      glp_set_row_bnds(lp, ++rows, type, lo, up);
      return rows;
    };
    Matrix a;
    // Every mission once.
    std::vector<int> mission_row(p.missions.size());
    for (int m = 0; m < missions; ++m) mission_row[static_cast<std::size_t>(m)] = add_row(GLP_FX, 1.0, 1.0);
    for (const auto& x : g.x) a.add(mission_row[x.mission], g.x_column[x.robot][x.mission], 1.0);
    // Every robot's load <= C.
    std::vector<int> load_row(p.robots.size());
    for (int r = 0; r < robots; ++r) {
      load_row[static_cast<std::size_t>(r)] = add_row(GLP_UP, 0.0, 0.0);
      a.add(load_row[static_cast<std::size_t>(r)], 1, -1.0);
    }
    for (const auto& x : g.x)
      a.add(load_row[x.robot], g.x_column[x.robot][x.mission],
            p.routed() ? p.routing[x.robot].work[x.mission] : p.duration[x.robot][x.mission]);
    if (p.routed()) {
      // A mission a robot does is reached once, from its start or another of its missions; each end
      // and each start leads to at most one mission; charging makes up for what the battery lacks.
      std::vector<std::vector<int>> in_row(p.robots.size(), std::vector<int>(p.missions.size(), 0));
      std::vector<std::vector<int>> out_row = in_row;
      std::vector<int> start_row(p.robots.size()), energy_row(p.robots.size(), 0);
      for (const auto& x : g.x) {
        const int column = g.x_column[x.robot][x.mission];
        in_row[x.robot][x.mission] = add_row(GLP_FX, 0.0, 0.0);
        a.add(in_row[x.robot][x.mission], column, -1.0);
        out_row[x.robot][x.mission] = add_row(GLP_UP, 0.0, 0.0);
        a.add(out_row[x.robot][x.mission], column, -1.0);
      }
      // Charging: the energy beyond what the robot may drain, at its rate (charge column), and a visit
      // to a spot (binary) whenever there is any: big-M rows switch it on.
      std::vector<int> beyond_row(p.robots.size(), 0);
      for (int r = 0; r < robots; ++r) {
        const auto ru = static_cast<std::size_t>(r);
        start_row[ru] = add_row(GLP_UP, 0.0, 1.0);
        if (!g.charge_column[ru]) continue;
        const auto& route = p.routing[ru];
        const int q = g.charge_column[ru], z = g.visit_column[ru];
        a.add(load_row[ru], q, 1.0);
        if (std::isfinite(route.station_detour)) a.add(load_row[ru], z, route.station_detour);
        if (std::isfinite(route.drain_allowance)) {
          double big = 1.0;
          for (std::size_t m = 0; m < p.missions.size(); ++m)
            if (g.x_column[ru][m]) big += route.work_drain[m];
          for (const auto& y : g.y)
            if (y.robot == ru) big += y.seconds * route.drain_per_approach_s;
          energy_row[ru] = add_row(GLP_UP, 0.0, route.drain_allowance);
          a.add(energy_row[ru], q, -route.charge_rate);
          beyond_row[ru] = add_row(GLP_UP, 0.0, route.drain_allowance);
          a.add(beyond_row[ru], z, -big);
          for (std::size_t m = 0; m < p.missions.size(); ++m)
            if (g.x_column[ru][m]) {
              a.add(energy_row[ru], g.x_column[ru][m], route.work_drain[m]);
              a.add(beyond_row[ru], g.x_column[ru][m], route.work_drain[m]);
            }
        }
        if (std::isfinite(route.before_last_allowance)) {
          const double allowed = route.before_last_allowance + planning::largest_sure_drain(p, ru);
          double big = 1.0;
          for (std::size_t m = 0; m < p.missions.size(); ++m)
            if (g.x_column[ru][m]) big += route.sure_drain[m];
          const int sure_row = add_row(GLP_UP, 0.0, allowed), sure_visit_row = add_row(GLP_UP, 0.0, allowed);
          a.add(sure_row, q, -route.charge_rate);
          a.add(sure_visit_row, z, -big);
          for (std::size_t m = 0; m < p.missions.size(); ++m)
            if (g.x_column[ru][m]) {
              a.add(sure_row, g.x_column[ru][m], route.sure_drain[m]);
              a.add(sure_visit_row, g.x_column[ru][m], route.sure_drain[m]);
            }
        }
      }
      for (std::size_t j = 0; j < g.y.size(); ++j) {
        const auto& y = g.y[j];
        const int column = first_y + static_cast<int>(j);
        a.add(in_row[y.robot][y.to], column, 1.0);
        a.add(y.from < 0 ? start_row[y.robot] : out_row[y.robot][static_cast<std::size_t>(y.from)], column, 1.0);
        a.add(load_row[y.robot], column, y.seconds);
        if (energy_row[y.robot]) {
          a.add(energy_row[y.robot], column, y.seconds * p.routing[y.robot].drain_per_approach_s);
          a.add(beyond_row[y.robot], column, y.seconds * p.routing[y.robot].drain_per_approach_s);
        }
      }
    }
    a.load(lp);

    search.start = start_of(p, g, out.best);
    search.bound = out.lower_bound;

    glp_iocp parm;
    glp_init_iocp(&parm);
    parm.presolve = GLP_ON;
    parm.msg_lev = GLP_MSG_OFF;
    parm.tm_lim = static_cast<int>(std::clamp(time_limit_s, 0.001, 1e6) * 1000.0);
    parm.cb_func = on_search;
    parm.cb_info = &search;
    parm.gmi_cuts = GLP_ON;
    parm.mir_cuts = GLP_ON;
    const int ret = glp_intopt(lp, &parm);
    const int status = glp_mip_status(lp);
    if (status == GLP_OPT || status == GLP_FEAS) {
      std::vector<int> robot_of(p.missions.size(), -1);
      for (const auto& x : g.x)
        if (glp_mip_col_val(lp, g.x_column[x.robot][x.mission]) > 0.5) robot_of[x.mission] = static_cast<int>(x.robot);
      const double span = planning::makespan(p, robot_of);
      if (span < out.best.makespan) out.best = {robot_of, span};
    }
    out.lower_bound = std::max(out.lower_bound, search.bound);
    if (ret == 0 && status == GLP_OPT) out.lower_bound = std::max(out.lower_bound, out.best.makespan - 1e-6 *
                                                                                       std::max(1.0, out.best.makespan));
    out.lower_bound = std::min(out.lower_bound, out.best.makespan);
    out.optimal = ret == 0 && status == GLP_OPT;
    glp_delete_prob(lp);
    return out;
  }
};

} // namespace

std::unique_ptr<planning::ScheduleSolver> make_milp_solver() { return std::make_unique<MilpSolver>(); }

} // namespace hemuro::optimize
