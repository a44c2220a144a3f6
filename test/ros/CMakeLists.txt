# The ros backend: its world against a scripted robot link (always), and against a real roscore on
# loopback with fake ROS robots (skipped, saying why, where ROS 1 is not installed).
hemuro_test(ros_world_test SOURCES ros_world_test.cpp LIBS hemuro)
hemuro_test(mission_interface_test SOURCES mission_interface_test.cpp LIBS hemuro nlohmann_json::nlohmann_json LABELS realtime)

set(fake_move_base "")
if(HEMURO_ROS1)
  add_executable(fake_move_base fake_move_base.cpp)
  target_link_libraries(fake_move_base PRIVATE PkgConfig::ROS1)
  set_target_properties(fake_move_base PROPERTIES CXX_STANDARD 17)  # as ros/ros1: ROS 1 message headers
  set(fake_move_base $<TARGET_FILE:fake_move_base>)
endif()
find_program(ROSTOPIC_PROGRAM rostopic)
set(roscore "${ROSCORE_PROGRAM}")
set(rostopic "${ROSTOPIC_PROGRAM}")
if(NOT ROSCORE_PROGRAM)
  set(roscore "")
endif()
if(NOT ROSTOPIC_PROGRAM)
  set(rostopic "")
endif()
hemuro_test(ros_backend_test SOURCES ros_backend_test.cpp LIBS hemuro LABELS "realtime;ros")
target_compile_definitions(ros_backend_test PRIVATE FAKE_MOVE_BASE="${fake_move_base}" ROSCORE="${roscore}" ROSTOPIC="${rostopic}")
