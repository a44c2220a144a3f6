# Each bench_<what> prints one figure per line: `name value [unit]`.
# hemuro_bench(NAME SOURCES... LIBS libs...)
function(hemuro_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} hemuro_warnings)
  target_compile_definitions(${name} PRIVATE HEMURO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

# -- physics (links the physics layer only) --
hemuro_bench(bench_physics SOURCES bench_physics.cpp LIBS hemuro_physics)
hemuro_bench(bench_world_load SOURCES bench_world_load.cpp LIBS hemuro_physics)

if(HEMURO_PHYSICS_ONLY)
  return()
endif()

# -- runtime --
hemuro_bench(bench_auction SOURCES bench_auction.cpp LIBS hemuro)
hemuro_bench(bench_chaos SOURCES bench_chaos.cpp LIBS hemuro)
hemuro_bench(bench_batch SOURCES bench_batch.cpp LIBS hemuro)
hemuro_bench(bench_scale SOURCES bench_scale.cpp user_scenario.cpp LIBS hemuro)
target_compile_definitions(bench_scale PRIVATE HEMURO_CLI="$<TARGET_FILE:hemuro_cli>")
add_dependencies(bench_scale hemuro_cli)
hemuro_bench(bench_web SOURCES bench_web.cpp LIBS hemuro PkgConfig::HTTPLIB)
hemuro_bench(bench_journal SOURCES bench_journal.cpp LIBS hemuro)

# -- hostile input: `hemuro check` on issue 9's files, each in its own process --
hemuro_bench(bench_hostile_input SOURCES bench_hostile_input.cpp ${PROJECT_SOURCE_DIR}/test/cli/cli_process.cpp
             LIBS util)
target_include_directories(bench_hostile_input PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_hostile_input PRIVATE HEMURO_CLI="$<TARGET_FILE:hemuro_cli>")
add_dependencies(bench_hostile_input hemuro_cli)

# -- allocations across processes: `hemuro run --nodes 2` against raw CAF remote round trips --
hemuro_bench(bench_remote SOURCES bench_remote.cpp remote_round_trips.cpp remote_scenario.cpp
             ${PROJECT_SOURCE_DIR}/test/cli/cli_process.cpp LIBS hemuro util)
target_include_directories(bench_remote PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_remote PRIVATE HEMURO_CLI="$<TARGET_FILE:hemuro_cli>")
add_dependencies(bench_remote hemuro_cli)

# -- the BASP guard: a remote round trip straight to the middleman and through the guard --
hemuro_bench(bench_basp_guard SOURCES bench_basp_guard.cpp LIBS hemuro)

# -- the command as a user runs it, a process each time: its start, and the hospital 4 x 32's whole-process real-time factor --
hemuro_bench(bench_startup SOURCES bench_startup.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(bench_startup PRIVATE HEMURO_CLI="$<TARGET_FILE:hemuro_cli>")
add_dependencies(bench_startup hemuro_cli)

# What a large run writes (history, events.log, report) as `hemuro run` writes it, and how long its
# report takes to open in Chromium.
hemuro_bench(bench_outputs SOURCES bench_outputs.cpp)
target_compile_definitions(bench_outputs PRIVATE HEMURO_CLI="$<TARGET_FILE:hemuro_cli>")
add_dependencies(bench_outputs hemuro_cli)
