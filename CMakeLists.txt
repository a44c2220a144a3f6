cmake_minimum_required(VERSION 3.25)
project(hemuro VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HEMURO_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HEMURO_BUILD_BENCH "Build the bench_* executables" ON)
option(HEMURO_WERROR "Treat warnings as errors" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(HemuroDependencies)
include(HemuroWarnings)
include(HemuroSanitizers)
include(HemuroModules)

# Each folder is one layer, built as an object library with only the
# dependencies that layer may use; `hemuro` is the one library they make up.
#   modules   : opening the parts built as shared modules (sdformat and assimp, GLPK, CAF's networking, ROS)
#   planning  : pure C++ (tasks, decomposition, estimates, allocation, battery rules)
#   input     : files that may be hostile, read within limits (YAML checked before it is built)
#   physics   : Bullet, urdfdom, assimp, sdformat; never CAF
#   config    : YAML -> validated scenario and model descriptions
#   protocols : CAF message types and typed actor interfaces
#   actors    : CAF actors
#   runtime   : assembles a run (actor system, clock, outputs)
#   report    : report.html and SVG charts of runs and batches
#   web       : the live dashboard and replays (a poll-based HTTP server of its own, web/http/)
#   cluster   : distributed runs over CAF's networking (nodes, their hub, the local launcher)
#   ros       : the ros backend (robots behind a middleware; ROS 1 in ros/ros1, optional) and hemuro's ROS face

# The fuzz build (scripts/fuzz): only the loaders, the journals and their libFuzzer targets, with clang.
option(HEMURO_FUZZ "Build only the loaders, the journals and the libFuzzer targets of test/fuzz (clang)" OFF)
if(HEMURO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HEMURO_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++ (Debian: clang, libclang-rt-14-dev)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(planning)
  add_subdirectory(input)
  add_subdirectory(storage)
  add_subdirectory(physics)
  add_subdirectory(config)
  enable_testing()
  add_subdirectory(test/fuzz)
  return()
endif()

option(HEMURO_PHYSICS_ONLY "Build only the physics layer, its tests and bench_physics" OFF)
if(HEMURO_PHYSICS_ONLY)
  add_subdirectory(input)
  add_subdirectory(physics)
  if(HEMURO_BUILD_BENCH)
    add_subdirectory(bench)
  endif()
  if(HEMURO_BUILD_TESTS)
    enable_testing()
    add_subdirectory(test)
  endif()
  return()
endif()

# The `hemuro` command opens the parts that bring heavy libraries as modules (cmake/HemuroModules.cmake).
set(HEMURO_MODULES ON)
add_subdirectory(modules)
add_subdirectory(planning)
add_subdirectory(optimize)
add_subdirectory(input)
add_subdirectory(history)
add_subdirectory(storage)
add_subdirectory(physics)
add_subdirectory(config)
add_subdirectory(protocols)
add_subdirectory(actors)
add_subdirectory(runtime)
add_subdirectory(report)
add_subdirectory(web)
add_subdirectory(ros)
add_subdirectory(cluster)

add_library(hemuro STATIC)
target_link_libraries(hemuro PUBLIC
  hemuro_modules hemuro_planning hemuro_optimize hemuro_input hemuro_history hemuro_storage hemuro_physics hemuro_config
  hemuro_protocols hemuro_actors hemuro_runtime hemuro_report hemuro_web hemuro_ros hemuro_cluster)
add_library(hemuro::hemuro ALIAS hemuro)

add_subdirectory(cli)

if(HEMURO_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(HEMURO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
