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
    fault_injector.cpp
    logger.cpp
    mission_owner.cpp
    recorder.cpp
    robot_agent.cpp
    scenario_tree.cpp
    service_front.cpp
    status_reporter.cpp
    supervisor.cpp
    world_actor.cpp
  DEPENDS hemuro_protocols hemuro_planning hemuro_physics hemuro_storage spdlog::spdlog)
