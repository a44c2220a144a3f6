# physics: the world model, its loaders and the two simulation backends.
# It never includes CAF or anything from actors/, protocols/ or runtime/.

set(HEMURO_PHYSICS_LOADER_SOURCES
  # -- loaders and inspection (assets: URDF, meshes, SDF worlds) --
  inertia_check.cpp
  inspect.cpp
  library_output.cpp
  mesh_loader.cpp
  shape_bounds.cpp
  static_world.cpp
  uri_resolver.cpp
  urdf_loader.cpp
  waypoints_file.cpp
  world_loader.cpp
)

set(HEMURO_PHYSICS_SIMULATION_SOURCES
  # -- simulation backends, planning grid, controllers --
  drive_controller.cpp
  flight_follower.cpp
  kinematic_world.cpp
  bullet_flight.cpp
  bullet_ground_motion.cpp
  bullet_scene.cpp
  bullet_world.cpp
  bullet_yield.cpp
  contact_counter.cpp
  flight_planner.cpp
  grid_planner.cpp
  ground_planner.cpp
  occupancy_grid.cpp
  path_follower.cpp
  traffic.cpp
)

hemuro_layer(hemuro_physics
  SOURCES ${HEMURO_PHYSICS_LOADER_SOURCES} ${HEMURO_PHYSICS_SIMULATION_SOURCES}
  DEPENDS hemuro_input Eigen3::Eigen PkgConfig::BULLET urdfdom::urdfdom_model assimp::assimp
          sdformat12::sdformat12 yaml-cpp spdlog::spdlog)
