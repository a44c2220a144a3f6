# The hemuro command line, run as a user would: exit codes and messages.
set(HEMURO_CLI $<TARGET_FILE:hemuro_cli>)
set(FIXTURES ${PROJECT_SOURCE_DIR}/test/config/fixtures)

# ENV: more NAME=VALUE for the environment (a list).
function(hemuro_cli_test name)
  cmake_parse_arguments(C "FAILS" "EXPECT" "ARGS;ENV" ${ARGN})
  set(environment "HEMURO_CACHE_DIR=${CMAKE_BINARY_DIR}/test-cache" ${C_ENV})
  add_test(NAME cli.${name} COMMAND ${HEMURO_CLI} ${C_ARGS} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 120 ENVIRONMENT "${environment}")
  if(C_FAILS)
    # A non-zero exit whose message matches: both must hold.
    add_test(NAME cli.${name}.exit COMMAND ${HEMURO_CLI} ${C_ARGS} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(cli.${name}.exit PROPERTIES WILL_FAIL TRUE TIMEOUT 120 ENVIRONMENT "${environment}")
  endif()
  if(C_EXPECT)
    set_tests_properties(cli.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${C_EXPECT}")
  endif()
endfunction()

hemuro_cli_test(help ARGS --help EXPECT "run.*check.*check-model.*check-world")
hemuro_cli_test(run_help ARGS run --help EXPECT "--realtime")
hemuro_cli_test(check_empty ARGS check scenarios/empty.yaml EXPECT "empty.yaml: ok")
hemuro_cli_test(run_empty ARGS run scenarios/empty.yaml --quiet --force --out ${CMAKE_CURRENT_BINARY_DIR}/out_empty
                EXPECT "4 offered, 4 completed, 0 failed, 0 lost")
hemuro_cli_test(missing_scenario FAILS ARGS check no/such/scenario.yaml EXPECT "no/such/scenario.yaml: no such file")
hemuro_cli_test(malformed_yaml FAILS ARGS check ${FIXTURES}/malformed.yaml EXPECT "malformed.yaml:[0-9]+: not valid YAML")
hemuro_cli_test(unknown_task FAILS ARGS check ${FIXTURES}/unknown_task.yaml
                EXPECT "unknown_task.yaml:4: missions\\[1\\].task: no robot in this scenario can do task 'flyToTheMoon'")
hemuro_cli_test(unknown_model FAILS ARGS run ${FIXTURES}/unknown_model.yaml
                EXPECT "robots\\[1\\].model: unknown model 'hovercraft'")
hemuro_cli_test(bad_decomposition FAILS ARGS check ${FIXTURES}/bad_decomposition.yaml
                EXPECT "bad_flight_model.yaml:[0-9]+: tasks.checkPosition: task 'checkPosition' step 2 'goTo' flies before takeOff")
hemuro_cli_test(negative_deadline FAILS ARGS check ${FIXTURES}/negative_deadline.yaml
                EXPECT "missions\\[0\\].deadline: must be between 0.001 and 1000000 \\(got -5\\)")
hemuro_cli_test(unknown_position FAILS ARGS run ${FIXTURES}/unknown_position.yaml
                EXPECT "missions\\[1\\].goals\\[0\\]: unknown position 'Room99'")
hemuro_cli_test(check_parameters ARGS check scenarios/hospital.yaml --set robots=4
                EXPECT "parameter  robots = 4 \\(int, default 2\\).*robot      Zeus")
hemuro_cli_test(set_ill_typed FAILS ARGS run scenarios/hospital.yaml --set robots=four
                EXPECT "hospital.yaml:[0-9]+: parameters.robots: --set robots=four: expected an int, got 'four'")
hemuro_cli_test(set_unknown FAILS ARGS run scenarios/hospital.yaml --set robotz=4
                EXPECT "parameters: --set robotz=4: unknown parameter 'robotz' \\(declared: robots, rounds")
hemuro_cli_test(set_out_of_range FAILS ARGS run scenarios/hospital.yaml --set rounds=0 EXPECT "--set rounds=0: must be >= 1")
hemuro_cli_test(set_malformed FAILS ARGS run scenarios/hospital.yaml --set robots EXPECT "--set 'robots': expected name=value")
hemuro_cli_test(set_twice FAILS ARGS check scenarios/hospital.yaml --set robots=2 --set robots=4
                EXPECT "parameter 'robots' is set twice")
# --quiet prints the summary and nothing per robot or per event.
add_test(NAME cli.run_quiet COMMAND ${HEMURO_CLI} run scenarios/empty.yaml --quiet --force --out ${CMAKE_CURRENT_BINARY_DIR}/out_quiet
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.run_quiet PROPERTIES PASS_REGULAR_EXPRESSION "missions +4 offered"
                     FAIL_REGULAR_EXPRESSION "Robo0|Robo1|distance_m|\\[CStation1\\]" TIMEOUT 120)
# --log-level: every bid is an event line at debug only.
hemuro_cli_test(run_log_debug ARGS run scenarios/empty.yaml --log-level debug --force --out ${CMAKE_CURRENT_BINARY_DIR}/out_log_debug
                EXPECT "Bidding [0-9.]+ for M0")
add_test(NAME cli.run_log_info COMMAND ${HEMURO_CLI} run scenarios/empty.yaml --force --out ${CMAKE_CURRENT_BINARY_DIR}/out_log_info
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.run_log_info PROPERTIES PASS_REGULAR_EXPRESSION "Mission M01" FAIL_REGULAR_EXPRESSION "Bidding" TIMEOUT 120)
add_test(NAME cli.run_log_off COMMAND ${HEMURO_CLI} run scenarios/empty.yaml --log-level off --force --out ${CMAKE_CURRENT_BINARY_DIR}/out_log_off
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.run_log_off PROPERTIES PASS_REGULAR_EXPRESSION "4 offered, 4 completed" FAIL_REGULAR_EXPRESSION "Mission M01" TIMEOUT 120)
hemuro_cli_test(run_log_bad FAILS ARGS run scenarios/empty.yaml --log-level chatty EXPECT "--log-level: chatty not in")
hemuro_cli_test(batch_seeds ARGS batch scenarios/empty.yaml --seeds 1-3 --jobs 2 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/out_batch
                EXPECT "Batch: 3 runs, 1 configurations, 2 jobs.*empty .* 3 .* 12/0/0/0 of 12")
# A run of a batch gives what `hemuro run` gives with the same parameters and seed.
set(SAME ${CMAKE_CURRENT_BINARY_DIR}/same)
add_test(NAME cli.same_as_run.single COMMAND ${HEMURO_CLI} run scenarios/hospital.yaml --set robots=4 --set allocator=contract_net
         --seed 2 --quiet --force --out ${SAME}/single WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.same_as_run.batch COMMAND ${HEMURO_CLI} batch scenarios/hospital.yaml --sweep robots=4
         --sweep allocator=contract_net,joint --seeds 2 --jobs 2 --quiet --out ${SAME}/batch WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.same_as_run COMMAND ${CMAKE_COMMAND} -DA=${SAME}/single
         -DB=${SAME}/batch/runs/001_hospital_allocator=contract_net_robots=4_seed=2 -P ${CMAKE_CURRENT_SOURCE_DIR}/same_outputs.cmake)
set_tests_properties(cli.same_as_run.single cli.same_as_run.batch PROPERTIES FIXTURES_SETUP same_as_run TIMEOUT 120)
set_tests_properties(cli.same_as_run PROPERTIES FIXTURES_REQUIRED same_as_run)
# Every configuration of Tables 14 and 15, both allocators: all missions completed, none failed, lost or unfinished.
add_test(NAME cli.batch_thesis_configurations_complete
         COMMAND ${HEMURO_CLI} batch --sweep-file sweeps/thesis.yaml --seeds 1 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/out_thesis
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.batch_thesis_configurations_complete PROPERTIES TIMEOUT 300
  PASS_REGULAR_EXPRESSION "Batch: 16 runs, 16 configurations"
  FAIL_REGULAR_EXPRESSION "[0-9]+/([1-9][0-9]*/[0-9]+/[0-9]+|[0-9]+/[1-9][0-9]*/[0-9]+|[0-9]+/[0-9]+/[1-9][0-9]*) of")
hemuro_cli_test(batch_unknown_parameter FAILS ARGS batch scenarios/empty.yaml --sweep robots=2,4 --out ${CMAKE_CURRENT_BINARY_DIR}/out_batch_bad
                EXPECT "empty.yaml: parameters: --set robots=2: unknown parameter 'robots' \\(declared: none\\)")
hemuro_cli_test(batch_bad_seeds FAILS ARGS batch scenarios/empty.yaml --seeds 5-1 EXPECT "--seeds 5-1: '5-1' runs backwards")
hemuro_cli_test(batch_nothing FAILS ARGS batch EXPECT "give scenario files or --sweep-file")
hemuro_cli_test(batch_bad_shard FAILS ARGS batch scenarios/empty.yaml --shard 5/4 EXPECT "--shard 5/4: I must be 1 to N")
hemuro_cli_test(batch_shard_text FAILS ARGS batch scenarios/empty.yaml --shard half EXPECT "--shard half: expected I/N")
hemuro_cli_test(batch_slurm_with_shard FAILS ARGS batch scenarios/empty.yaml --slurm --shard 1/2
                EXPECT "--slurm gives every array task its shard: leave out --shard")
hemuro_cli_test(batch_wait_without_slurm FAILS ARGS batch scenarios/empty.yaml --wait EXPECT "--partition, --time and --wait go with --slurm")
hemuro_cli_test(batch_merge_with_sweep FAILS ARGS batch scenarios/empty.yaml --merge out/x
                EXPECT "--merge OUT \\[DIR...\\] takes no sweep")
hemuro_cli_test(batch_merge_no_shards FAILS ARGS batch --merge ${CMAKE_CURRENT_BINARY_DIR}/merged scenarios
                EXPECT "scenarios: holds no shard of a batch \\(no shard.json in it or in scenarios/shards/\\*/\\)")
hemuro_cli_test(batch_merge_no_folder FAILS ARGS batch --merge ${CMAKE_CURRENT_BINARY_DIR}/merged no/such/folder
                EXPECT "no/such/folder: no such folder")
hemuro_cli_test(bad_realtime FAILS ARGS run scenarios/empty.yaml --realtime=-2 EXPECT "--realtime needs a finite factor > 0")

# check-model / check-world, on the project's assets and on broken ones.
set(PHYSICS_FIXTURES ${PROJECT_SOURCE_DIR}/test/physics/fixtures)
hemuro_cli_test(check_model_rosbot ARGS check-model models/urdf/rosbot2.urdf EXPECT "links \\(")
hemuro_cli_test(check_world_hospital ARGS check-world worlds/hospital/hospital.sdf EXPECT "Reception")
hemuro_cli_test(check_world_warehouse ARGS check-world worlds/warehouse/warehouse.sdf EXPECT "UAVBase")
hemuro_cli_test(check_hospital ARGS check scenarios/hospital.yaml EXPECT "hospital.yaml: ok")
hemuro_cli_test(broken_urdf FAILS ARGS check-model ${PHYSICS_FIXTURES}/urdf/malformed.urdf
                EXPECT "malformed.urdf: XML line [0-9]+, column [0-9]+: malformed XML")
hemuro_cli_test(missing_mesh FAILS
                ARGS check-model ${PHYSICS_FIXTURES}/urdf/missing_mesh.urdf --package-path ${PHYSICS_FIXTURES}/urdf/packages
                EXPECT "missing_mesh.urdf: link 'base_link' / collision 1 'shell' / mesh: cannot resolve: no file")
hemuro_cli_test(unknown_model_uri FAILS ARGS check-world ${PHYSICS_FIXTURES}/worlds/unknown_model.sdf
                EXPECT "unknown_model.sdf: /sdf/world.*/include\\[1\\]/uri: line 9: unknown model 'no_such_model'")
hemuro_cli_test(malformed_sdf FAILS ARGS check-world ${PHYSICS_FIXTURES}/worlds/malformed.sdf
                EXPECT "malformed.sdf: XML line 6, <link>: malformed XML")

# Real third-party assets, read in place: only where ../shared/realdata exists.
set(REALDATA ${PROJECT_SOURCE_DIR}/../shared/realdata)
if(EXISTS ${REALDATA}/p3dx_description/urdf/pioneer3dx.urdf)
  hemuro_cli_test(check_model_real_pioneer
                  ARGS check-model ${REALDATA}/p3dx_description/urdf/pioneer3dx.urdf --package-path ${REALDATA}
                  EXPECT "links \\(14\\)")
endif()
if(EXISTS ${REALDATA}/small_warehouse/worlds/no_roof_small_warehouse.world)
  hemuro_cli_test(check_world_aws_warehouse
                  ARGS check-world ${REALDATA}/small_warehouse/worlds/no_roof_small_warehouse.world
                       --model-path ${REALDATA}/small_warehouse/models
                  EXPECT "shapes: 25")
else()
  message(STATUS "../shared/realdata not found: the real-asset CLI tests are left out")
endif()

# Faults from the command line, and chaos campaigns: every random schedule must keep every invariant.
hemuro_cli_test(run_with_faults ARGS run scenarios/empty.yaml --quiet --force --out ${CMAKE_CURRENT_BINARY_DIR}/out_faults
                --fault "crash Robo0 at 8" --fault "kill-owner CStation1 at 12" --drop 0.02 --delay 0.2
                EXPECT "4 offered, 4 completed, 0 failed, 0 lost.*invariants      all hold")
hemuro_cli_test(unknown_fault_target FAILS ARGS run scenarios/empty.yaml --fault "crash Zeus at 3"
                EXPECT "--fault 'crash Zeus at 3': nothing named 'Zeus'")
hemuro_cli_test(malformed_fault FAILS ARGS run scenarios/empty.yaml --fault "explode Robo0 at 3"
                EXPECT "unknown fault 'explode'")
hemuro_cli_test(chaos_empty_300 ARGS chaos scenarios/empty.yaml --runs 300 --jobs 2 --seed 1
                --out ${CMAKE_CURRENT_BINARY_DIR}/chaos_empty EXPECT "\nviolations 0\n")
hemuro_cli_test(chaos_empty_32 ARGS chaos scenarios/empty_32.yaml --runs 60 --jobs 2 --seed 2
                --out ${CMAKE_CURRENT_BINARY_DIR}/chaos_empty_32 EXPECT "\nviolations 0\n")
hemuro_cli_test(chaos_hospital ARGS chaos scenarios/hospital.yaml --runs 30 --jobs 2 --seed 3
                --out ${CMAKE_CURRENT_BINARY_DIR}/chaos_hospital EXPECT "\nviolations 0\n")
set_tests_properties(cli.chaos_empty_300 cli.chaos_empty_32 cli.chaos_hospital PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
# A world compiled into the cache folder, then found current there.
hemuro_cli_test(check_world_compile ARGS check-world ${PHYSICS_FIXTURES}/worlds/published/published.world --compile
                EXPECT "world 'default'.*compiled: .*published-[0-9a-f]+\\.hcw")
hemuro_cli_test(check_world_published ARGS check-world ${PHYSICS_FIXTURES}/worlds/published/published.world
                EXPECT "shapes: 7 \\(box 4, mesh 2, plane 1\\)")

# Issue 9 through the binary: hostile files, usage errors, the terminal, the default output folder.
hemuro_test(cli_hostile_test SOURCES hostile_cli_test.cpp cli_process.cpp LIBS util)
target_include_directories(cli_hostile_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(cli_hostile_test PRIVATE HEMURO_CLI="$<TARGET_FILE:hemuro_cli>")
add_dependencies(cli_hostile_test hemuro_cli)

# Batches in shards, merged and resumed (issue 22), through the binary.
hemuro_test(cli_batch_shards_test SOURCES batch_shards_test.cpp cli_process.cpp LIBS util nlohmann_json::nlohmann_json)
target_include_directories(cli_batch_shards_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(cli_batch_shards_test PRIVATE HEMURO_CLI="$<TARGET_FILE:hemuro_cli>")
add_dependencies(cli_batch_shards_test hemuro_cli)

# Only what a command needs (cmake/HemuroModules.cmake): `--help` and a run of a compiled world load no module
# and none of the libraries that the modules bring (the loader's LD_DEBUG=libs names every library it
# initialises); a missing module is a clear error naming what needs it; an installed hemuro finds its own.
set(heavy "calling init: [^\n]*(libsdformat|libignition|libassimp|libglpk|libroscpp|librosconsole|liblog4cxx|libicu|libboost|libcaf_io|libcaf_openssl|libcpp-httplib|libssl|libcrypto|libhemuro_)")
add_test(NAME cli.help_loads_no_module COMMAND ${HEMURO_CLI} --help)
set_tests_properties(cli.help_loads_no_module PROPERTIES ENVIRONMENT "LD_DEBUG=libs" FAIL_REGULAR_EXPRESSION "${heavy}"
                     PASS_REGULAR_EXPRESSION "calling init: [^\n]*libcaf_core")
add_test(NAME cli.compile_hospital_for_the_lean_run COMMAND ${HEMURO_CLI} check scenarios/hospital.yaml WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.run_of_a_compiled_world_loads_no_module
         COMMAND ${HEMURO_CLI} run scenarios/hospital.yaml --quiet --force --out ${CMAKE_CURRENT_BINARY_DIR}/out_lean
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.compile_hospital_for_the_lean_run PROPERTIES FIXTURES_SETUP lean_run
                     ENVIRONMENT "HEMURO_CACHE_DIR=${CMAKE_BINARY_DIR}/test-cache")
set_tests_properties(cli.run_of_a_compiled_world_loads_no_module PROPERTIES FIXTURES_REQUIRED lean_run TIMEOUT 120
                     ENVIRONMENT "LD_DEBUG=libs;HEMURO_CACHE_DIR=${CMAKE_BINARY_DIR}/test-cache"
                     FAIL_REGULAR_EXPRESSION "${heavy}" PASS_REGULAR_EXPRESSION "8 offered, 8 completed")
set(no_modules "HEMURO_MODULE_PATH=${CMAKE_CURRENT_BINARY_DIR}/no_modules")
hemuro_cli_test(world_sources_module_missing FAILS ENV ${no_modules} HEMURO_CACHE_DIR=off ARGS check scenarios/hospital.yaml
  EXPECT "hospital.yaml: world: [^\n]*hospital.sdf: reading an SDF world \\(libsdformat\\) needs hemuro's world_sources module, which is missing: no [^\n]*no_modules/libhemuro_world_sources.so")
hemuro_cli_test(nodes_module_missing FAILS ENV ${no_modules} ARGS node scenarios/empty.yaml --listen 0 --realtime=10
  EXPECT "a world node \\(CAF's networking\\) needs hemuro's nodes module, which is missing")
add_test(NAME cli.installed_finds_its_modules
         COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/installed
                 -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/installed.cmake)
set_tests_properties(cli.installed_finds_its_modules PROPERTIES TIMEOUT 300)

# `hemuro check` checks the work (runtime/work_check.hpp): goals, starts and spots free and reachable on the
# occupancy grid by a robot that may go there; each problem names the mission, the goal and the robots tried.
set(WORK ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)
hemuro_cli_test(check_goal_in_wall FAILS ARGS check ${WORK}/goal_in_wall.yaml
  EXPECT "goal_in_wall.yaml:5: missions\\[1\\].goals\\[0\\]: goal 1 \\(10.00, 3.00\\) of mission M02 \\(deliverSmallSample\\): no robot that can do deliverSmallSample reaches it: p3dx \\(Afrodite\\): goal \\(10.00, 3.00\\) is closer than 0.[0-9]+ m to an obstacle; rosbot2 \\(Thor\\): goal \\(10.00, 3.00\\) is closer than")
hemuro_cli_test(check_goal_outside_world FAILS ARGS check ${WORK}/goal_outside_world.yaml
  EXPECT "goal_outside_world.yaml:5: missions\\[1\\].goals\\[0\\]: goal 1 \\(42.00, 7.00\\) of mission M02 \\(inspectPlace\\): lies outside the world, whose geometry spans x -12.60..12.60, y -5.00..21.00 m")
hemuro_cli_test(check_goal_cut_off FAILS ARGS check ${WORK}/goal_cut_off.yaml
  EXPECT "goal_cut_off.yaml:6: missions\\[1\\].goals\\[0\\]: [^\n]*p3dx \\(Afrodite\\): no path from \\(-2.00, 7.00\\) to \\(11.40, 3.60\\): no free cells connect them")
hemuro_cli_test(check_start_in_wall FAILS ARGS check ${WORK}/start_in_wall.yaml
  EXPECT "start_in_wall.yaml:5: robot 'Thor': starts at \\(10.00, 3.00\\) inside an obstacle")
# --plan draws the free space per robot model, every position named; also when the work has problems.
set(plan_script ${CMAKE_CURRENT_SOURCE_DIR}/plan_names.cmake)
add_test(NAME cli.check_plan_names_every_position
         COMMAND ${CMAKE_COMMAND} -DHEMURO=${HEMURO_CLI} -DSOURCE=${PROJECT_SOURCE_DIR} -DPLAN=${CMAKE_CURRENT_BINARY_DIR}/plan.html
                 -DWAYPOINTS=${PROJECT_SOURCE_DIR}/worlds/hospital/hospital.waypoints.yaml
                 "-DNAMES=Afrodite\;Thor\;Athena\;Zeus\;CStation1/Spot1\;CStation1/Spot3\;CStation2/Spot1" -DEXIT=0
                 -P ${plan_script} -- scenarios/hospital.yaml --set robots=4)
add_test(NAME cli.check_plan_shows_the_problems
         COMMAND ${CMAKE_COMMAND} -DHEMURO=${HEMURO_CLI} -DSOURCE=${PROJECT_SOURCE_DIR} -DPLAN=${CMAKE_CURRENT_BINARY_DIR}/plan_bad.html
                 -DWAYPOINTS=${PROJECT_SOURCE_DIR}/worlds/hospital/hospital.waypoints.yaml "-DNAMES=Afrodite\;Thor" -DEXIT=1
                 "-DPROBLEM=missions[1].goals[0]: goal 1 (10.00, 3.00) of mission M02" -P ${plan_script} -- ${WORK}/goal_in_wall.yaml)
set_tests_properties(cli.check_plan_names_every_position cli.check_plan_shows_the_problems PROPERTIES TIMEOUT 120
                     ENVIRONMENT "HEMURO_CACHE_DIR=${CMAKE_BINARY_DIR}/test-cache")

# The dashboard's options through the binary (issue 21): refused at once, a taken port refused.
hemuro_test(cli_dashboard_test SOURCES dashboard_cli_test.cpp cli_process.cpp LIBS util)
target_include_directories(cli_dashboard_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(cli_dashboard_test PRIVATE HEMURO_CLI="$<TARGET_FILE:hemuro_cli>")
add_dependencies(cli_dashboard_test hemuro_cli)

# Runs that outlive their process: resume, interrupts, checked writes, campaign counts (issues 21, 23).
hemuro_test(cli_durable_test SOURCES durable_cli_test.cpp cli_process.cpp LIBS hemuro util nlohmann_json::nlohmann_json
            LABELS realtime)
target_include_directories(cli_durable_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(cli_durable_test PRIVATE HEMURO_CLI="$<TARGET_FILE:hemuro_cli>")
add_dependencies(cli_durable_test hemuro_cli)
# Parameters that take effect or say so (issue 21 item 9).
hemuro_cli_test(check_strict_unused_parameter FAILS
                ARGS check ${FIXTURES}/extends_parameters/replaces_auction.yaml --set allocator=contract_net --strict
                EXPECT "parameters.allocator: --set allocator=contract_net: parameter 'allocator' has no effect.*auction: section used it.*--strict: 1 warning")
hemuro_cli_test(check_lists_unused_parameters
                ARGS check ${FIXTURES}/extends_parameters/replaces_auction.yaml
                EXPECT "allocator = joint \\(joint\\|contract_net, default joint; no effect\\).*warning .*parameter 'allocator' has no effect")
hemuro_cli_test(run_prints_only_parameters_in_effect
                ARGS run ${FIXTURES}/extends_parameters/replaces_auction.yaml --set allocator=contract_net --quiet
                     --force --out ${CMAKE_CURRENT_BINARY_DIR}/out_replaces_auction
                EXPECT "parameter 'allocator' has no effect.*parameters +fleet=2 start_battery=80 rounds=1 emergency=false pace=relaxed deadline=90[\r\n]")
hemuro_cli_test(check_reports_robots_cut_by_the_base
                ARGS check ${FIXTURES}/extends_parameters/own_robots.yaml
                EXPECT "own_robots.yaml:6: robots: lists 3 robots, but robot_count: 2 in .*parameters.yaml:22 keeps the first 2")

# A subcommand misspelt is named as unknown, with the nearest one.
hemuro_cli_test(unknown_subcommand FAILS ARGS rn EXPECT "unknown subcommand 'rn' \\(did you mean 'run'\\?\\)")

# xacro: a model file's urdf_args reach the robot's body; check-model honours ROS_PACKAGE_PATH.
hemuro_cli_test(check_xacro_model_with_arguments ARGS check ${FIXTURES}/xacro_robot/scenario.yaml
                EXPECT "model      argued_ugv \\(ugv, 1 task, radius 0\\.566 m, URDF .*robot\\.urdf\\.xacro\\)")
set(XACRO_WS ${PROJECT_SOURCE_DIR}/test/physics/fixtures/xacro/ws)
add_test(NAME cli.check_model_follows_ros_package_path
         COMMAND ${HEMURO_CLI} check-model ${XACRO_WS}/src/hemuro_bases/sensor_robot_description/urdf/sensor_robot.urdf.xacro
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.check_model_follows_ros_package_path PROPERTIES TIMEOUT 60
                     ENVIRONMENT "ROS_PACKAGE_PATH=/no/such/folder:${XACRO_WS}"
                     PASS_REGULAR_EXPRESSION "robot 'sensor_robot'.*front_laser_link")
add_test(NAME cli.check_model_without_ros_package_path
         COMMAND ${HEMURO_CLI} check-model ${XACRO_WS}/src/hemuro_bases/sensor_robot_description/urdf/sensor_robot.urdf.xacro
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.check_model_without_ros_package_path PROPERTIES TIMEOUT 60 ENVIRONMENT "ROS_PACKAGE_PATH="
                     PASS_REGULAR_EXPRESSION "line 5, \\$\\(find hemuro_sensors\\): resource not found: unknown package 'hemuro_sensors'")
hemuro_cli_test(check_model_expands_xacro
                ARGS check-model ${XACRO_WS}/src/hemuro_bases/diff_drive_description/urdf/diff_drive.urdf.xacro --expand
                EXPECT "<inertia ixx=\"0\\.06960416666666668\"")
