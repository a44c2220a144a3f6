#pragma once
// The exact baseline: planning::ScheduleProblem as a mixed-integer program,
// solved by GLPK's branch and cut within a time limit, started from the greedy
// schedule. x[r][m] = 1 when robot r does mission m; every mission once; every
// robot's load <= C; minimise C. In the routed form the load counts approaches
// y[r][from][to] in [0, 1] (each mission of r reached once, each end and start
// left at most once: for a fixed x this is a bipartite matching, whose LP is
// integral, so only x need be binary) and the charging time the drain beyond
// the allowance forces. It gives the optimum, or the best schedule found and a
// proven lower bound when the time runs out.

#include "planning/schedule_problem.hpp"

#include <memory>

namespace hemuro::optimize {

std::unique_ptr<planning::ScheduleSolver> make_milp_solver();

} // namespace hemuro::optimize
