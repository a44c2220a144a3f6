# web: the live dashboard and the replay of a finished run (cpp-httplib); the
# page's files (web/page/) are embedded at build time.
foreach(asset index.html app.js style.css)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/page/${asset})
endforeach()
file(READ page/index.html INDEX_HTML)
file(READ page/app.js APP_JS)
file(READ page/style.css STYLE_CSS)
configure_file(page_assets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cpp @ONLY)

hemuro_layer(hemuro_web
  SOURCES access.cpp dashboard.cpp dashboard_server.cpp event_log.cpp live_pump.cpp page_requests.cpp scene.cpp
          ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cpp
  DEPENDS hemuro_config hemuro_history hemuro_physics hemuro_report hemuro_runtime PkgConfig::HTTPLIB
          nlohmann_json::nlohmann_json spdlog::spdlog)
# The `hemuro` command serves the dashboard through the dashboard module (web/dashboard_module.hpp), so that a run
# without --web loads neither cpp-httplib nor OpenSSL.
if(HEMURO_MODULES)
  hemuro_front(hemuro_web_front SOURCES dashboard_front.cpp DEPENDS hemuro_runtime nlohmann_json::nlohmann_json)
  hemuro_module(dashboard SOURCES dashboard_module.cpp LIBS hemuro)
endif()
