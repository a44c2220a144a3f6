# `hemuro batch --slurm` against a real single-node Slurm that the test starts (skipped, saying why,
# where this machine cannot run slurmd). One test at a time: the job arrays fill the machine's cores.
add_executable(slurm_test slurm_test.cpp local_slurm.cpp ../cli/cli_process.cpp)
target_link_libraries(slurm_test PRIVATE util nlohmann_json::nlohmann_json GTest::gtest_main GTest::gmock hemuro_warnings)
target_include_directories(slurm_test PRIVATE ${PROJECT_SOURCE_DIR}/test/cli)
target_compile_definitions(slurm_test PRIVATE HEMURO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HEMURO_CLI="$<TARGET_FILE:hemuro_cli>")
add_dependencies(slurm_test hemuro_cli)
gtest_discover_tests(slurm_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "HEMURO_CACHE_DIR=${CMAKE_BINARY_DIR}/test-cache" LABELS slurm RUN_SERIAL TRUE
                                TIMEOUT 240)
