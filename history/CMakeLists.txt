# history: what happened in a run, as plain records (history.jsonl), and the
# checks over it. Standard C++, planning's value types and nlohmann-json only.
hemuro_layer(hemuro_history
  SOURCES
    event.cpp
    figures.cpp
    invariants.cpp
    jsonl.cpp
    live_feed.cpp
    mission_goals.cpp
    refusals.cpp
    robot_path.cpp
    missions.cpp
    thinning.cpp
  DEPENDS nlohmann_json::nlohmann_json)
