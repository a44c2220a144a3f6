# Tests of the physics layer; they link hemuro_physics only.
hemuro_test(kinematic_world_test SOURCES kinematic_world_test.cpp LIBS hemuro_physics)
hemuro_test(occupancy_grid_test SOURCES occupancy_grid_test.cpp LIBS hemuro_physics)
hemuro_test(grid_planner_test SOURCES grid_planner_test.cpp LIBS hemuro_physics)
hemuro_test(bullet_world_test SOURCES bullet_world_test.cpp LIBS hemuro_physics)
hemuro_test(bullet_yield_test SOURCES bullet_yield_test.cpp LIBS hemuro_physics)
hemuro_test(bullet_traffic_test SOURCES bullet_traffic_test.cpp LIBS hemuro_physics)
hemuro_test(road_map_test SOURCES road_map_test.cpp LIBS hemuro_physics)
# -- asset loaders (URDF, meshes, SDF worlds) and the project's own robots and worlds --
hemuro_test(asset_loader_test
  SOURCES uri_resolver_test.cpp mesh_loader_test.cpp urdf_loader_test.cpp world_loader_test.cpp hostile_assets_test.cpp
          published_worlds_test.cpp importer_guard_test.cpp
          waypoints_file_test.cpp inspect_test.cpp
  LIBS hemuro_physics)
hemuro_test(xacro_test SOURCES xacro_published_test.cpp xacro_constructs_test.cpp xacro_expression_test.cpp
            LIBS hemuro_physics)
hemuro_test(asset_worlds_test SOURCES authored_worlds_test.cpp aws_warehouse_test.cpp LIBS hemuro_physics)
hemuro_test(hospital_world_test SOURCES hospital_world_test.cpp LIBS hemuro_physics)
hemuro_test(warehouse_world_test SOURCES warehouse_world_test.cpp LIBS hemuro_physics)
# the committed worlds are what tools/worldgen/worldgen.py generates
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME worldgen_files_are_current
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/worldgen/worldgen.py --check)
endif()
hemuro_test(motion_control_test SOURCES motion_control_test.cpp LIBS hemuro_physics)
hemuro_test(world_cache_test SOURCES world_cache_test.cpp LIBS hemuro_physics)
hemuro_test(free_space_test SOURCES free_space_test.cpp LIBS hemuro_physics)
