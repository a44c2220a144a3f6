# The layer test: what each layer may include, as an allowlist (docs/design.md, "Layers").
#   cmake -DSOURCE_DIR=<repository> -P test/layers/check_layers.cmake
#
# Each #include in a layer's folder must name
#   - a header of the C++ standard library,
#   - a header of the layer's own folder,
#   - a header of a layer that its line below lists, or
#   - a header of a library that its line lists (the include prefixes of each library are below).
# Anything else fails, naming the file, the line and the include. A top-level folder holding C++
# files that is neither a layer nor one of `not_layers` fails too.
#
# Adding a layer is one line under "Layers": `layer(NAME USES...)`, where USES are layers and
# libraries. A sub-folder follows its layer's line unless it has a line of its own, like physics'
# sub-folders: then its files follow that line, they may also use the public headers of its layer
# (the files directly in the layer's folder), and the sub-folder is private: only its own files and
# the lines that name it (a sibling's `layer(physics/bullet physics/navigation ...)`) may include it.
# Headers in a `detail/` folder without a line of its own are private to their layer. One line per
# layer, so that branches that add layers merge cleanly.

cmake_minimum_required(VERSION 3.25)

# -- Libraries: the include prefixes of each ("dir/" matches a folder, anything else one header) --
set(library_caf      caf/)
set(library_eigen    Eigen/)
set(library_bullet   btBulletCollisionCommon.h btBulletDynamicsCommon.h LinearMath/ BulletCollision/ BulletDynamics/)
set(library_urdfdom  urdf_parser/ urdf_model/ urdf_world/ urdf_sensor/ urdf_exception/ console_bridge/)
set(library_tinyxml  tinyxml.h tinyxml2.h)
set(library_assimp   assimp/)
set(library_sdformat sdf/ gz/math/ ignition/math/)
set(library_spdlog   spdlog/)
set(library_fmt      fmt/)
set(library_yaml     yaml-cpp/)
set(library_json     nlohmann/)
set(library_cli11    CLI/)
set(library_glpk     glpk.h)
set(library_posix    unistd.h fcntl.h poll.h signal.h netdb.h ifaddrs.h sys/ net/ netinet/ arpa/)
set(library_dl       dlfcn.h)
set(library_httplib  httplib.h)
set(library_ros1     ros/ actionlib/ actionlib_msgs/ move_base_msgs/ nav_msgs/ sensor_msgs/ std_msgs/ geometry_msgs/)

# -- Layers, lowest first: what each may use besides its own folder and the standard library --
macro(layer name)
  list(APPEND layers ${name})
  set(uses_${name} ${ARGN})
endmacro()
layer(modules   posix dl)
layer(planning)
layer(optimize  planning glpk modules)
layer(history   planning json)
layer(storage   posix)
layer(input     yaml)
layer(physics   eigen)
layer(physics/assets     input eigen urdfdom tinyxml assimp sdformat yaml spdlog fmt modules)
layer(physics/navigation eigen spdlog fmt)
layer(physics/compiled   physics/navigation eigen spdlog fmt)
layer(physics/kinematic  physics/navigation eigen spdlog fmt)
layer(physics/bullet     physics/assets physics/navigation eigen bullet spdlog fmt)
layer(config    planning input yaml)
layer(protocols planning history caf)
layer(actors    planning history storage physics protocols caf spdlog fmt)
layer(runtime   planning optimize input history storage physics config protocols actors caf spdlog fmt json)
layer(report    planning history config physics runtime eigen)
layer(web       planning history config physics runtime report json spdlog fmt posix)
layer(ros/ros1  ros1 modules)
layer(ros       planning history config physics runtime web ros/ros1 json spdlog fmt modules)
layer(cluster   planning history storage physics config protocols actors runtime caf spdlog fmt json posix modules)
layer(cli       planning input history physics config runtime report web ros cluster cli11 spdlog fmt posix)

# Top-level folders of C++ that are not layers: they may include anything.
set(not_layers bench test tools)

set(standard_library
  algorithm any array atomic barrier bit bitset cassert cctype cerrno cfenv cfloat charconv chrono cinttypes
  climits clocale cmath codecvt compare complex concepts condition_variable coroutine csetjmp csignal cstdarg
  cstddef cstdint cstdio cstdlib cstring ctime cuchar cwchar cwctype deque exception execution filesystem format
  forward_list fstream functional future initializer_list iomanip ios iosfwd iostream istream iterator latch
  limits list locale map memory memory_resource mutex new numbers numeric optional ostream queue random ranges
  ratio regex scoped_allocator semaphore set shared_mutex source_location span sstream stack stdexcept
  stop_token streambuf string string_view syncstream system_error thread tuple type_traits typeindex typeinfo
  unordered_map unordered_set utility valarray variant vector version)
set(cxx_globs *.hpp *.cpp *.h *.cc *.hh *.cxx *.ipp *.inl *.tpp)

if(NOT SOURCE_DIR)
  message(FATAL_ERROR "usage: cmake -DSOURCE_DIR=<repository> -P check_layers.cmake")
endif()

# The prefixes a layer may include: its top-level folder, its layers' folders, its libraries'.
# (Sub-layers inside those folders are checked apart: is_private.)
function(allowed_prefixes layer out)
  string(REGEX REPLACE "/.*" "" top ${layer})
  set(prefixes ${top}/)
  foreach(use ${uses_${layer}})
    if(use IN_LIST layers)
      list(APPEND prefixes ${use}/)
    elseif(DEFINED library_${use})
      list(APPEND prefixes ${library_${use}})
    else()
      message(FATAL_ERROR "check_layers.cmake: layer(${layer} ...) uses '${use}', which is neither a layer nor a library")
    endif()
  endforeach()
  set(${out} ${prefixes} PARENT_SCOPE)
endfunction()

function(is_allowed target prefixes out)
  set(${out} FALSE PARENT_SCOPE)
  if(target IN_LIST standard_library)
    set(${out} TRUE PARENT_SCOPE)
    return()
  endif()
  foreach(p ${prefixes})
    string(LENGTH "${p}" n)
    string(SUBSTRING "${target}" 0 ${n} head)
    if((p MATCHES "/$" AND head STREQUAL p) OR target STREQUAL p)
      set(${out} TRUE PARENT_SCOPE)
      return()
    endif()
  endforeach()
endfunction()

# A header inside a sub-layer (a sub-folder with a line of its own) that `layer` may not include:
# only the sub-layer itself and the lines naming it may.
function(is_private target layer out)
  layer_of("${target}" owner)
  set(${out} FALSE PARENT_SCOPE)
  if(owner MATCHES "/" AND NOT owner STREQUAL layer AND NOT owner IN_LIST uses_${layer})
    set(${out} TRUE PARENT_SCOPE)
  endif()
endfunction()

# The most specific layer line for a file's folder ("physics/bullet" before "physics").
function(layer_of rel out)
  set(best "")
  foreach(l ${layers})
    string(LENGTH "${l}/" n)
    string(SUBSTRING "${rel}" 0 ${n} head)
    string(LENGTH "${best}" best_n)
    if(head STREQUAL "${l}/" AND n GREATER best_n)
      set(best ${l})
    endif()
  endforeach()
  set(${out} ${best} PARENT_SCOPE)
endfunction()

set(violations "")

# Every line of `file`, numbered: brackets, semicolons and backslashes would split CMake lists.
function(check_file file layer)
  file(RELATIVE_PATH rel ${SOURCE_DIR} ${file})
  string(REGEX REPLACE "/.*" "" top ${layer})
  allowed_prefixes(${layer} prefixes)
  file(READ ${file} content)
  foreach(c "\\" ";" "[" "]")
    string(REPLACE "${c}" " " content "${content}")
  endforeach()
  string(REPLACE "\n" ";" lines "${content}")
  set(number 0)
  set(found "")
  foreach(line IN LISTS lines)
    math(EXPR number "${number} + 1")
    if(NOT line MATCHES "^[ \t]*#[ \t]*include")
      continue()
    endif()
    if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*([<\"])([^>\"]+)[>\"]")
      string(STRIP "${line}" line)
      string(APPEND found "  ${rel}:${number}: ${line}: not a <header> or \"header\" the check can read\n")
      continue()
    endif()
    set(target ${CMAKE_MATCH_2})
    if(CMAKE_MATCH_1 STREQUAL "<")
      set(shown "<${target}>")
    else()
      set(shown "\"${target}\"")
    endif()
    is_allowed("${target}" "${prefixes}" ok)
    is_private("${target}" ${layer} private)
    if(private)
      layer_of("${target}" owner)
      string(APPEND found "  ${rel}:${number}: #include ${shown}: ${owner}/ is private to itself and the lines naming it\n")
    elseif(NOT ok)
      set(listed ${top} ${uses_${layer}} "the standard library")
      string(REPLACE ";" ", " listed "${listed}")
      string(APPEND found "  ${rel}:${number}: #include ${shown}: not allowed in ${layer}/ (it may use ${listed})\n")
    elseif(target MATCHES "^([^/]+)/(.*/)?detail/" AND NOT CMAKE_MATCH_1 STREQUAL top)
      string(APPEND found "  ${rel}:${number}: #include ${shown}: the internals (detail/) of ${CMAKE_MATCH_1}/ are private to it\n")
    endif()
  endforeach()
  set(violations "${violations}${found}" PARENT_SCOPE)
endfunction()

file(GLOB top_entries RELATIVE ${SOURCE_DIR} ${SOURCE_DIR}/*)
list(SORT top_entries)
foreach(top ${top_entries})
  if(NOT IS_DIRECTORY ${SOURCE_DIR}/${top} OR top MATCHES "^\\." OR top IN_LIST not_layers
     OR EXISTS ${SOURCE_DIR}/${top}/CMakeCache.txt)
    continue()
  endif()
  set(globs "")
  foreach(g ${cxx_globs})
    list(APPEND globs ${SOURCE_DIR}/${top}/${g})
  endforeach()
  file(GLOB_RECURSE files ${globs})
  list(SORT files)
  if(NOT top IN_LIST layers)
    if(files)
      string(APPEND violations "  ${top}/: holds C++ files but is no layer: add a layer(${top} ...) line to test/layers/check_layers.cmake and a row to docs/design.md\n")
    endif()
    continue()
  endif()
  foreach(f ${files})
    file(RELATIVE_PATH rel ${SOURCE_DIR} ${f})
    layer_of(${rel} layer)
    check_file(${f} ${layer})
  endforeach()
endforeach()

if(violations)
  message(FATAL_ERROR "layer boundaries crossed (test/layers/check_layers.cmake, docs/design.md \"Layers\"):\n${violations}")
endif()
message(STATUS "layer boundaries hold")
