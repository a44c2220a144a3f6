# optimize: exact solvers behind planning's pure interfaces (planning/schedule_problem.hpp),
# on Debian's GLPK. Nothing else of hemuro.
hemuro_layer(hemuro_optimize
  SOURCES milp_schedule.cpp
  DEPENDS hemuro_planning GLPK::glpk)
# The `hemuro` command opens it as the milp module (modules/module.hpp) when it solves a baseline.
if(HEMURO_MODULES)
  hemuro_front(hemuro_optimize_front SOURCES milp_front.cpp DEPENDS hemuro_planning)
  hemuro_module(milp SOURCES milp_module.cpp LIBS hemuro)
endif()
