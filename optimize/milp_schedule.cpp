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
  std::vector<std::pair<std::size_t, std::size_t>> column;  // column index (1-based, past C) -> (robot, mission)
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
    Search search;
    search.problem = &p;
    // Column 1: C, the makespan. Then one binary per (robot, mission) the robot can do.
    glp_add_cols(lp, 1);
    glp_set_col_bnds(lp, 1, GLP_LO, out.lower_bound, 0.0);
    glp_set_obj_coef(lp, 1, 1.0);
    for (std::size_t r = 0; r < p.robots.size(); ++r)
      for (std::size_t m = 0; m < p.missions.size(); ++m)
        if (p.can(r, m)) search.column.push_back({r, m});
    const int n = static_cast<int>(search.column.size());
    glp_add_cols(lp, n);
    for (int j = 0; j < n; ++j) glp_set_col_kind(lp, j + 2, GLP_BV);
    // Rows: one per mission (done once), one per robot (its load <= C).
    const int missions = static_cast<int>(p.missions.size()), robots = static_cast<int>(p.robots.size());
    glp_add_rows(lp, missions + robots);
    for (int m = 0; m < missions; ++m) glp_set_row_bnds(lp, m + 1, GLP_FX, 1.0, 1.0);
    for (int r = 0; r < robots; ++r) glp_set_row_bnds(lp, missions + r + 1, GLP_UP, 0.0, 0.0);
    std::vector<int> ia{0}, ja{0};
    std::vector<double> ar{0.0};
    for (int j = 0; j < n; ++j) {
      const auto [r, m] = search.column[static_cast<std::size_t>(j)];
      ia.push_back(static_cast<int>(m) + 1), ja.push_back(j + 2), ar.push_back(1.0);
      ia.push_back(missions + static_cast<int>(r) + 1), ja.push_back(j + 2), ar.push_back(p.duration[r][m]);
    }
    for (int r = 0; r < robots; ++r) ia.push_back(missions + r + 1), ja.push_back(1), ar.push_back(-1.0);
    glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());

    search.start.assign(static_cast<std::size_t>(n) + 2, 0.0);
    search.start[1] = out.best.makespan;
    for (int j = 0; j < n; ++j) {
      const auto [r, m] = search.column[static_cast<std::size_t>(j)];
      search.start[static_cast<std::size_t>(j) + 2] = out.best.robot_of[m] == static_cast<int>(r) ? 1.0 : 0.0;
    }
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
      for (int j = 0; j < n; ++j)
        if (glp_mip_col_val(lp, j + 2) > 0.5) {
          const auto [r, m] = search.column[static_cast<std::size_t>(j)];
          robot_of[m] = static_cast<int>(r);
        }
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
