# actors: the CAF actors of a run. Each header starts with what the actor
# receives, sends, owns and who supervises it.
hemuro_layer(hemuro_actors
  SOURCES
    battery_manager.cpp
    bidder.cpp
    charging_station.cpp
    directory.cpp
    environment.cpp
    executor.cpp
    fleet_supervisor.cpp
    logger.cpp
    mission_owner.cpp
    robot_agent.cpp
    status_reporter.cpp
    world_actor.cpp
  DEPENDS hemuro_protocols hemuro_planning hemuro_physics spdlog::spdlog)
