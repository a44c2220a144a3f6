# physics: the world model, its loaders and the two simulation backends.
# It never includes CAF or anything from actors/, protocols/ or runtime/.
# Public headers (what other layers include) sit in this folder; the
# implementation is in sub-folders by concern.

set(HEMURO_PHYSICS_ASSET_SOURCES
  # -- assets: URDF, meshes, SDF worlds, named positions, inspection --
  assets/assimp_import.cpp
  assets/inertia_check.cpp
  assets/inspect.cpp
  assets/library_output.cpp
  assets/binary_stl.cpp
  assets/collada_fix.cpp
  assets/importer_guard.cpp
  assets/builtin_models.cpp
  assets/cache_folder.cpp
  assets/file_guard.cpp
  assets/include_walk.cpp
  assets/world_instancing.cpp
  assets/mesh_loader.cpp
  assets/shape_bounds.cpp
  assets/sdf_output.cpp
  assets/static_world.cpp
  assets/package_index.cpp
  assets/uri_resolver.cpp
  assets/urdf_loader.cpp
  assets/xacro_builtins.cpp
  assets/xacro_expander.cpp
  assets/xacro_expression.cpp
  assets/xacro_numbers.cpp
  assets/xacro_output.cpp
  assets/xacro_substitution.cpp
  assets/xacro_text.cpp
  assets/waypoints_file.cpp
  assets/world_loader.cpp
)

set(HEMURO_PHYSICS_NAVIGATION_SOURCES
  # -- navigation: occupancy grids, planners, path and flight following, traffic --
  navigation/drive_controller.cpp
  navigation/flight_follower.cpp
  navigation/flight_planner.cpp
  navigation/footprint.cpp
  navigation/grid_planner.cpp
  navigation/ground_planner.cpp
  navigation/occupancy_grid.cpp
  navigation/path_follower.cpp
  navigation/road_map.cpp
  navigation/straight_navigation.cpp
  navigation/traffic.cpp
)

set(HEMURO_PHYSICS_BACKEND_SOURCES
  # -- the two backends behind World --
  compiled/compiled_world.cpp
  compiled/world_cache.cpp
  compiled/route_oracle.cpp
  kinematic/kinematic_world.cpp
  bullet/bullet_flight.cpp
  bullet/bullet_ground_motion.cpp
  bullet/bullet_scene.cpp
  bullet/bullet_world.cpp
  bullet/bullet_yield.cpp
  bullet/contact_counter.cpp
  bullet/free_space.cpp
  bullet/start_check.cpp
)

hemuro_layer(hemuro_physics
  SOURCES ${HEMURO_PHYSICS_ASSET_SOURCES} ${HEMURO_PHYSICS_NAVIGATION_SOURCES} ${HEMURO_PHYSICS_BACKEND_SOURCES}
  DEPENDS hemuro_input Eigen3::Eigen PkgConfig::BULLET urdfdom::urdfdom_model assimp::assimp
          sdformat12::sdformat12 yaml-cpp spdlog::spdlog)

# The `hemuro` command reads SDF worlds and assimp's meshes through the world_sources module
# (physics/assets/world_sources_module.hpp), so that a run of a compiled world loads neither library.
if(HEMURO_MODULES)
  hemuro_front(hemuro_physics_front SOURCES assets/world_sources_front.cpp DEPENDS Eigen3::Eigen)
  hemuro_module(world_sources SOURCES assets/world_sources_module.cpp LIBS hemuro)
endif()
