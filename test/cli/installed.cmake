# hemuro installed (cmake --install) into a folder of its own: each module is found beside the installed
# command, never in the build tree, and a module missing from the installation is a clear error.
# Run as: cmake -DBUILD=<build folder> -DPREFIX=<folder> -DSOURCE=<repository> -P installed.cmake
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX} RESULT_VARIABLE code OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD} --prefix ${PREFIX} failed: ${err}")
endif()
set(hemuro ${PREFIX}/bin/hemuro)
unset(ENV{HEMURO_MODULE_PATH})
set(ENV{HEMURO_CACHE_DIR} off)  # every world from its source files: the world_sources module

# `expect(NAME EXIT CODE MATCH regex ARGS args...)`: runs the installed hemuro, checks its exit code and output.
function(expect name)
  cmake_parse_arguments(E "" "EXIT;MATCH" "ARGS" ${ARGN})
  execute_process(COMMAND ${hemuro} ${E_ARGS} WORKING_DIRECTORY ${SOURCE} RESULT_VARIABLE code OUTPUT_VARIABLE out
                  ERROR_VARIABLE err TIMEOUT 120)
  if(NOT code EQUAL E_EXIT OR NOT "${out}${err}" MATCHES "${E_MATCH}")
    message(FATAL_ERROR "${name}: hemuro ${E_ARGS}: exit ${code} (expected ${E_EXIT}), output not matching '${E_MATCH}':\n${out}${err}")
  endif()
  message(STATUS "${name}: ok")
endfunction()

expect(world_sources EXIT 0 MATCH "hospital.yaml: ok" ARGS check scenarios/hospital.yaml)
expect(milp EXIT 0 MATCH "Exact baseline \\(MILP" ARGS compare scenarios/hospital.yaml --allocators contract_net --milp-time 1
       --out ${PREFIX}/compare)
expect(nodes EXIT 1 MATCH "--tls no/such/folder: not a folder" ARGS run scenarios/empty.yaml --nodes 2 --realtime=10 --tls no/such/folder)
expect(run EXIT 0 MATCH "4 offered, 4 completed" ARGS run scenarios/empty.yaml --quiet --out ${PREFIX}/empty)
expect(dashboard EXIT 0 MATCH "Dashboard: http://127.0.0.1:[0-9]+/" ARGS run scenarios/empty.yaml --web 0 --web-linger 0 --quiet
       --out ${PREFIX}/empty_web)

file(GLOB sources_module ${PREFIX}/lib*/hemuro/libhemuro_world_sources.so)
if(NOT sources_module)
  message(FATAL_ERROR "no libhemuro_world_sources.so under ${PREFIX}/lib*/hemuro")
endif()
file(REMOVE ${sources_module})
string(REPLACE "." "\\." missing "${sources_module}")
expect(missing_module EXIT 1
       MATCH "hospital\\.sdf: reading an SDF world \\(libsdformat\\) needs hemuro's world_sources module, which is missing: no ${missing}"
       ARGS check scenarios/hospital.yaml)
expect(without_it EXIT 0 MATCH "4 offered, 4 completed" ARGS run scenarios/empty.yaml --quiet --out ${PREFIX}/empty_without_it)
file(REMOVE_RECURSE ${PREFIX})
