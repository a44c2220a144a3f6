# optimize: exact solvers behind planning's pure interfaces (planning/schedule_problem.hpp),
# on Debian's GLPK. Nothing else of hemuro.
hemuro_layer(hemuro_optimize
  SOURCES milp_schedule.cpp
  DEPENDS hemuro_planning GLPK::glpk)
