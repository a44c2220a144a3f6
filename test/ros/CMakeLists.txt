# The ros backend: its world against a scripted robot link (always), and against a real roscore on
# loopback with fake ROS robots (skipped, saying why, where ROS 1 is not installed).
hemuro_test(ros_world_test SOURCES ros_world_test.cpp LIBS hemuro)

set(fake_move_base "")
if(HEMURO_ROS1)
  add_executable(fake_move_base fake_move_base.cpp)
  target_link_libraries(fake_move_base PRIVATE PkgConfig::ROS1)
  set_target_properties(fake_move_base PROPERTIES CXX_STANDARD 17)  # as ros/ros1: ROS 1 message headers
  set(fake_move_base $<TARGET_FILE:fake_move_base>)
endif()
set(roscore "${ROSCORE_PROGRAM}")
if(NOT ROSCORE_PROGRAM)
  set(roscore "")
endif()
hemuro_test(ros_backend_test SOURCES ros_backend_test.cpp LIBS hemuro LABELS "realtime;ros")
target_compile_definitions(ros_backend_test PRIVATE FAKE_MOVE_BASE="${fake_move_base}" ROSCORE="${roscore}")
