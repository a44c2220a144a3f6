# web: the live dashboard and the replay of a finished run, on a server of its own (web/http/); the
# page's files (web/page/) are embedded at build time.
foreach(asset index.html app.js style.css)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/page/${asset})
endforeach()
file(READ page/index.html INDEX_HTML)
file(READ page/app.js APP_JS)
file(READ page/style.css STYLE_CSS)
configure_file(page_assets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cpp @ONLY)

hemuro_layer(hemuro_web
  SOURCES access.cpp dashboard.cpp event_log.cpp intake_gate.cpp live_pump.cpp log_stream.cpp page_requests.cpp
          scene.cpp http/listener.cpp http/request.cpp http/response.cpp http/server.cpp
          ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cpp
  DEPENDS hemuro_config hemuro_history hemuro_physics hemuro_report hemuro_runtime
          nlohmann_json::nlohmann_json spdlog::spdlog)
