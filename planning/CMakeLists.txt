# planning: the pure core (rmf_task's house style): tasks, decomposition,
# estimates, prices, allocation policies, battery and charging rules.
# Standard C++ only: no CAF, no physics, no I/O.
hemuro_layer(hemuro_planning
  SOURCES
    allocation.cpp
    assignment.cpp
    atomic_task.cpp
    battery_pack.cpp
    battery_rule.cpp
    bid_rules.cpp
    candidate_index.cpp
    book_fact.cpp
    charging.cpp
    charging_session.cpp
    decomposition.cpp
    estimate.cpp
    mission.cpp
    mission_book.cpp
    path_oracle.cpp
    refusal.cpp
    robot_book.cpp
    schedule_problem.cpp
    station_reach.cpp
    work_log.cpp
    work_queue.cpp)
