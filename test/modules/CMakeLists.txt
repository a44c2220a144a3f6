# The module loader (modules/module.hpp): every module of the build opens and answers; a missing module,
# a file that is no module, one that cannot be loaded and one of another build are clear errors.
get_property(modules GLOBAL PROPERTY HEMURO_MODULES)
set(names "")
foreach(m ${modules})
  string(REGEX REPLACE "^hemuro_module_" "" n ${m})
  list(APPEND names ${n})
endforeach()
string(REPLACE ";" "," names "${names}")

# Two modules that the loader must refuse, in a folder of their own.
set(strays ${CMAKE_CURRENT_BINARY_DIR}/strays)
add_library(test_module_no_entry MODULE no_entry.cpp)
add_library(test_module_other_build MODULE other_build.cpp)
target_include_directories(test_module_other_build PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_module_other_build PRIVATE HEMURO_MODULE_ABI="hemuro 0.0.0 build elsewhere")
set_target_properties(test_module_no_entry PROPERTIES OUTPUT_NAME hemuro_no_entry LIBRARY_OUTPUT_DIRECTORY ${strays})
set_target_properties(test_module_other_build PROPERTIES OUTPUT_NAME hemuro_other_build LIBRARY_OUTPUT_DIRECTORY ${strays})

hemuro_test(modules_test SOURCES modules_test.cpp LIBS hemuro_modules hemuro_planning)
target_compile_definitions(modules_test PRIVATE HEMURO_MODULE_DIR="${HEMURO_MODULE_BUILD_DIR}" HEMURO_STRAY_MODULES="${strays}"
                                                HEMURO_BUILT_MODULES="${names}")
add_dependencies(modules_test test_module_no_entry test_module_other_build ${modules})
