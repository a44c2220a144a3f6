# Every dependency is a Debian 12 package; scripts/bootstrap installs them.
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)

# CAF 0.17.6 ships neither a CMake config nor a .pc file.
find_path(CAF_INCLUDE_DIR caf/all.hpp REQUIRED)
find_library(CAF_CORE_LIBRARY caf_core REQUIRED)
find_library(CAF_IO_LIBRARY caf_io REQUIRED)
find_library(CAF_OPENSSL_LIBRARY caf_openssl REQUIRED)  # libcaf-dev depends on libcaf-openssl0.17
if(NOT TARGET CAF::core)
  add_library(CAF::core UNKNOWN IMPORTED)
  set_target_properties(CAF::core PROPERTIES
    IMPORTED_LOCATION ${CAF_CORE_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${CAF_INCLUDE_DIR}
    INTERFACE_LINK_LIBRARIES Threads::Threads)
  add_library(CAF::io UNKNOWN IMPORTED)
  set_target_properties(CAF::io PROPERTIES
    IMPORTED_LOCATION ${CAF_IO_LIBRARY}
    INTERFACE_LINK_LIBRARIES CAF::core)
  add_library(CAF::openssl UNKNOWN IMPORTED)
  set_target_properties(CAF::openssl PROPERTIES
    IMPORTED_LOCATION ${CAF_OPENSSL_LIBRARY}
    INTERFACE_LINK_LIBRARIES CAF::io)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# find_package(Bullet CONFIG) is broken on Debian (relative include path).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(sdformat12 REQUIRED)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
# GLPK (libglpk-dev) ships neither a CMake config nor a .pc file: the exact allocation baseline (optimize/).
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
if(NOT TARGET GLPK::glpk)
  add_library(GLPK::glpk UNKNOWN IMPORTED)
  set_target_properties(GLPK::glpk PROPERTIES IMPORTED_LOCATION ${GLPK_LIBRARY} INTERFACE_INCLUDE_DIRECTORIES ${GLPK_INCLUDE_DIR})
endif()
# cpp-httplib's client, for the dashboard's tests and bench_web (the dashboard serves on its own web/http/):
# Debian builds cpp-httplib as a shared library.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
if(HEMURO_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# ROS 1 (optional): the ros backend and hemuro's ROS interface (ros/ros1). On where the packages are
# found; -DHEMURO_WITH_ROS=OFF leaves it out. The messages are headers only.
option(HEMURO_WITH_ROS "Build the ros backend where ROS 1 is installed" ON)
set(HEMURO_ROS1 OFF)
if(HEMURO_WITH_ROS)
  pkg_check_modules(ROS1 QUIET IMPORTED_TARGET roscpp actionlib)
  find_path(ROS1_MOVE_BASE_MSGS move_base_msgs/MoveBaseAction.h)
  find_path(ROS1_NAV_MSGS nav_msgs/Odometry.h)
  find_path(ROS1_SENSOR_MSGS sensor_msgs/BatteryState.h)
  find_path(ROS1_STD_MSGS std_msgs/String.h)
  find_program(ROSCORE_PROGRAM roscore)
  if(ROS1_FOUND AND ROS1_MOVE_BASE_MSGS AND ROS1_NAV_MSGS AND ROS1_SENSOR_MSGS AND ROS1_STD_MSGS)
    set(HEMURO_ROS1 ON)
    message(STATUS "ROS 1 found (roscpp ${ROS1_roscpp_VERSION}): the ros backend is on")
  else()
    message(STATUS "ROS 1 not found (libroscpp-dev, libactionlib-dev, libmove-base-msgs-dev, libnav-msgs-dev, "
                   "libsensor-msgs-dev, libstd-msgs-dev): the ros backend is off")
  endif()
endif()
