# libFuzzer targets (configure with -DHEMURO_FUZZ=ON and clang, in a build folder of their own:
# scripts/fuzz): the loaders and the owners' journals. Each fuzz_<target> runs as a CTest for a bounded time and fails on a crash, a hang
# (-timeout), a leak or too much memory (-rss_limit_mb). What it finds goes to a corpus in the build
# folder; its seeds are test/fuzz/corpus/<loader> and the project's own files of that kind (SEEDS),
# read in place. HEMURO_FUZZ_SECONDS sets the time per target.
set(HEMURO_FUZZ_SECONDS 10 CACHE STRING "Seconds each fuzz target runs as a CTest")

function(hemuro_fuzz_target name)
  cmake_parse_arguments(F "" "" "LIBS;SEEDS" ${ARGN})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
  target_compile_definitions(fuzz_${name} PRIVATE HEMURO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  file(MAKE_DIRECTORY ${work})
  add_test(NAME fuzz.${name}
           COMMAND fuzz_${name} -max_total_time=${HEMURO_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                   -print_final_stats=1 ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${F_SEEDS})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 600 ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/test/sanitizers/lsan.supp;UBSAN_OPTIONS=print_stacktrace=1")
endfunction()

set(src ${PROJECT_SOURCE_DIR})
hemuro_fuzz_target(scenario LIBS hemuro_config hemuro_planning hemuro_input
                   SEEDS ${src}/scenarios ${src}/test/config/fixtures)
hemuro_fuzz_target(model LIBS hemuro_config hemuro_planning hemuro_input SEEDS ${src}/models)
hemuro_fuzz_target(urdf LIBS hemuro_physics hemuro_input SEEDS ${src}/models/urdf ${src}/test/physics/fixtures/urdf)
hemuro_fuzz_target(mesh LIBS hemuro_physics hemuro_input)
hemuro_fuzz_target(journal LIBS hemuro_storage hemuro_planning)
hemuro_fuzz_target(xacro LIBS hemuro_physics hemuro_input SEEDS ${src}/test/physics/fixtures/xacro)
