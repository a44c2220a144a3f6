# ros: the ros backend (robots behind a middleware, ros/middleware.hpp, as a physics::World) and
# hemuro's own face to the middleware. The middleware-neutral part is always built; ros1/ (roscpp,
# actionlib) where ROS 1 is found (HEMURO_ROS1, cmake/HemuroDependencies.cmake).
set(ros_depends hemuro_runtime hemuro_web hemuro_physics nlohmann_json::nlohmann_json spdlog::spdlog)
if(HEMURO_ROS1)
  # ROS 1's generated message headers use std::allocator<void>::rebind, gone in C++20: C++17 here.
  hemuro_layer(hemuro_ros1 STATIC SOURCES ros1/ros1_middleware.cpp DEPENDS PkgConfig::ROS1)
  set_target_properties(hemuro_ros1 PROPERTIES CXX_STANDARD 17)
  list(APPEND ros_depends hemuro_ros1)
  # The `hemuro` command opens ROS 1 as the ros1 module (ros/ros1/ros1_module.hpp), for the ros backend only.
  if(HEMURO_MODULES)
    hemuro_front(hemuro_ros_front SOURCES middleware_front.cpp)
    hemuro_module(ros1 SOURCES ros1/ros1_module.cpp LIBS hemuro_ros1)
    set_target_properties(hemuro_module_ros1 PROPERTIES CXX_STANDARD 17)
  endif()
endif()
hemuro_layer(hemuro_ros SOURCES middleware.cpp mission_interface.cpp ros_run.cpp ros_world.cpp DEPENDS ${ros_depends})
target_compile_definitions(hemuro_ros PRIVATE HEMURO_WITH_ROS1=$<BOOL:${HEMURO_ROS1}>)
