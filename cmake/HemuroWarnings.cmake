add_library(hemuro_warnings INTERFACE)
# -Wrestrict and -Wmaybe-uninitialized: GCC 12 false positives in std::string
# concatenation (GCC PR 105329) and in CAF 0.17's deserialisation templates.
target_compile_options(hemuro_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-unused-parameter
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict -Wno-maybe-uninitialized>)
if(HEMURO_WERROR)
  target_compile_options(hemuro_warnings INTERFACE -Werror)
endif()

# hemuro_layer(NAME [STATIC] SOURCES... DEPENDS deps...) declares one folder's object library, or a
# static library for a layer that other layers' own tests link through them (an object library's
# files are linked only where it is named directly).
function(hemuro_layer name)
  cmake_parse_arguments(L "STATIC" "" "SOURCES;DEPENDS" ${ARGN})
  if(L_STATIC)
    add_library(${name} STATIC ${L_SOURCES})
  else()
    add_library(${name} OBJECT ${L_SOURCES})
  endif()
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${L_DEPENDS} PRIVATE hemuro_warnings)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
