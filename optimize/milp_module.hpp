#pragma once
// The milp module (libhemuro_milp.so, modules/module.hpp): the exact baseline on GLPK, opened by the
// `hemuro` command only when it solves one (milp_front.cpp); its entry is milp_module.cpp.

#include "planning/schedule_problem.hpp"

#include <memory>

namespace hemuro::optimize {

struct MilpModule {
  std::unique_ptr<planning::ScheduleSolver> (*make_milp_solver)();
};

} // namespace hemuro::optimize
