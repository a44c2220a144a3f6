// make_milp_solver() in the `hemuro` command: from the milp module (optimize/milp_module.hpp), so that
// GLPK is loaded only by a command that solves the exact baseline.
#include "optimize/milp_module.hpp"
#include "optimize/milp_schedule.hpp"

#include "modules/module.hpp"

namespace hemuro::optimize {

std::unique_ptr<planning::ScheduleSolver> make_milp_solver() {
  return modules::table<MilpModule>("milp", "the exact baseline (GLPK)").make_milp_solver();
}

} // namespace hemuro::optimize
