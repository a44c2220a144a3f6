#pragma once
// The exact baseline: planning::ScheduleProblem as a mixed-integer program,
// solved by GLPK's branch and cut within a time limit, started from the greedy
// schedule. x[r][m] = 1 when robot r does mission m; every mission once; every
// robot's total duration <= C; minimise C. It gives the optimum, or the best
// schedule found and a proven lower bound when the time runs out.

#include "planning/schedule_problem.hpp"

#include <memory>

namespace hemuro::optimize {

std::unique_ptr<planning::ScheduleSolver> make_milp_solver();

} // namespace hemuro::optimize
