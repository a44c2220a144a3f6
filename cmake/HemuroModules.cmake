# Modules (modules/module.hpp, docs/design.md "Modules"): the parts of hemuro that bring heavy libraries
# (libsdformat and assimp, GLPK, CAF's networking, ROS), built as shared modules that the `hemuro` command
# opens only when a command needs them. The command links a front in place of each module's code: the
# same functions, forwarding to the module. Tests and benchmarks link `hemuro`, which holds that code itself.
include(GNUInstallDirs)

# What a module must match to be opened: the version and this build folder (a module of another build is
# refused with a clear error, never half loaded).
if(NOT HEMURO_BUILD_ID)
  string(RANDOM LENGTH 12 ALPHABET 0123456789abcdef id)
  set(HEMURO_BUILD_ID ${id} CACHE INTERNAL "Identifies the modules of this build folder")
endif()
set(HEMURO_MODULE_ABI "hemuro ${PROJECT_VERSION} build ${HEMURO_BUILD_ID}")
# Where the modules go: the build tree's modules/ (beside build/hemuro); installed, lib/hemuro.
set(HEMURO_MODULE_BUILD_DIR ${CMAKE_BINARY_DIR}/modules)
set(HEMURO_MODULE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/hemuro)
file(RELATIVE_PATH HEMURO_INSTALLED_MODULE_DIR ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/hemuro)

# hemuro_module(NAME SOURCES... LIBS libs... [ABI text]) builds libhemuro_NAME.so: its entry file (which
# uses HEMURO_MODULE_ENTRY, modules/module_entry.hpp) and what it links, all of it inside the module
# (nothing of hemuro is exported but the entry), every symbol resolved at link time.
function(hemuro_module name)
  cmake_parse_arguments(M "" "ABI" "SOURCES;LIBS" ${ARGN})
  if(NOT M_ABI)
    set(M_ABI ${HEMURO_MODULE_ABI})
  endif()
  set(target hemuro_module_${name})
  add_library(${target} MODULE ${M_SOURCES})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ${M_LIBS} hemuro_warnings)
  target_compile_definitions(${target} PRIVATE HEMURO_MODULE_ABI="${M_ABI}")
  target_link_options(${target} PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined -Wl,--as-needed)
  set_target_properties(${target} PROPERTIES OUTPUT_NAME hemuro_${name} PREFIX lib
                        LIBRARY_OUTPUT_DIRECTORY ${HEMURO_MODULE_BUILD_DIR} CXX_VISIBILITY_PRESET hidden)
  install(TARGETS ${target} LIBRARY DESTINATION ${HEMURO_MODULE_INSTALL_DIR})
  set_property(GLOBAL APPEND PROPERTY HEMURO_MODULES ${target})
endfunction()

# hemuro_front(NAME SOURCES... DEPENDS deps...): the object library of a module's front, linked by the
# `hemuro` command only (cli/CMakeLists.txt), ahead of `hemuro`, so that the module's own code is not.
function(hemuro_front name)
  hemuro_layer(${name} ${ARGN})
  target_link_libraries(${name} PUBLIC hemuro_modules)
  set_property(GLOBAL APPEND PROPERTY HEMURO_FRONTS ${name})
endfunction()
