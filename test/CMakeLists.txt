# hemuro_test(NAME SOURCES... [LIBS libs...] [LABELS labels...]) adds one GoogleTest executable.
function(hemuro_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main GTest::gmock hemuro_warnings)
  target_compile_definitions(${name} PRIVATE HEMURO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Compiled worlds and built-in models go to a cache folder in the build tree, never the home folder.
  set(properties ENVIRONMENT "HEMURO_CACHE_DIR=${CMAKE_BINARY_DIR}/test-cache")
  if(T_LABELS)
    list(APPEND properties LABELS "${T_LABELS}")
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()

add_subdirectory(physics)
if(HEMURO_PHYSICS_ONLY)
  return()
endif()

add_subdirectory(planning)
add_subdirectory(optimize)
add_subdirectory(input)
add_subdirectory(history)
add_subdirectory(storage)
add_subdirectory(config)
add_subdirectory(protocols)
add_subdirectory(actors)
add_subdirectory(runtime)
add_subdirectory(report)
add_subdirectory(cli)
add_test(NAME layers.includes_respect_the_layers
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.cmake)
add_test(NAME layers.check_fails_on_forbidden_includes
         COMMAND ${CMAKE_COMMAND} -DLAYERS_DIR=${CMAKE_CURRENT_SOURCE_DIR}/layers -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers_selftest.cmake)
