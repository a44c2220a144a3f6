# The layer check can fail: run on fixtures/forbidden it must fail and name every violation there
# (file:line and include); run on fixtures/allowed it must pass.
#   cmake -DLAYERS_DIR=<repository>/test/layers -P check_layers_selftest.cmake
cmake_minimum_required(VERSION 3.25)

function(run_check tree result output)
  execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${LAYERS_DIR}/fixtures/${tree} -P ${LAYERS_DIR}/check_layers.cmake
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${result} ${code} PARENT_SCOPE)
  set(${output} "${out}${err}" PARENT_SCOPE)
endfunction()

run_check(allowed code out)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "the check rejects fixtures/allowed, which respects the layers:\n${out}")
endif()

run_check(forbidden code out)
if(code EQUAL 0)
  message(FATAL_ERROR "the check passes fixtures/forbidden, which crosses the layers:\n${out}")
endif()
set(expected
  "planning/leak.hpp:4: #include <caf/all.hpp>: not allowed in planning/"
  "config/bullet.cpp:2: #include <btBulletCollisionCommon.h>: not allowed in config/"
  "config/bullet.cpp:3: #include <LinearMath/btVector3.h>: not allowed in config/"
  "cli/main.cpp:2: #include \"actors/robot_agent.hpp\": not allowed in cli/"
  "cli/main.cpp:3: #include <caf/all.hpp>: not allowed in cli/"
  "actors/peek.cpp:2: #include \"physics/detail/bullet_world.hpp\": the internals (detail/) of physics/ are private"
  "actors/peek.cpp:3: #include \"physics/assets/mesh_reader.hpp\": physics/assets/ is private"
  "physics/navigation/planner.cpp:2: #include \"physics/bullet/bullet_world.hpp\": physics/bullet/ is private"
  "physics/world.hpp:3: #include \"physics/kinematic/kinematic_world.hpp\": physics/kinematic/ is private"
  "physics/newsub/loader.cpp:2: #include \"config/scenario.hpp\": not allowed in physics/"
  "history/record.cpp:1: #include <stdio.h>: not allowed in history/"
  "history/record.cpp:2: #include HISTORY_HEADER: not a <header>"
  "stray/: holds C++ files but is no layer")
set(missing "")
foreach(line IN LISTS expected)
  string(FIND "${out}" "${line}" at)
  if(at EQUAL -1)
    string(APPEND missing "  ${line}\n")
  endif()
endforeach()
if(missing)
  message(FATAL_ERROR "the check on fixtures/forbidden did not report:\n${missing}its output:\n${out}")
endif()
string(REGEX MATCHALL "\n +[a-z_][a-z_/.]*(:[0-9]+)?: " reported "${out}")
list(LENGTH reported n)
list(LENGTH expected n_expected)
if(NOT n EQUAL n_expected)
  message(FATAL_ERROR "the check on fixtures/forbidden reported ${n} violations, expected ${n_expected}:\n${out}")
endif()
message(STATUS "the layer check fails where it must")
