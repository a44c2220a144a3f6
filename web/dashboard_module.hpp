#pragma once
// The dashboard module (libhemuro_dashboard.so, modules/module.hpp): the dashboard's web server on
// cpp-httplib and OpenSSL. The `hemuro` command opens it only for `run --web` and `serve`
// (dashboard_front.cpp); its entry is dashboard_module.cpp.

#include "web/dashboard_server.hpp"

namespace hemuro::web {

struct DashboardModule {
  std::unique_ptr<DashboardServer> (*make_dashboard_server)(Scene scene, std::shared_ptr<EventLog> log,
                                                            std::shared_ptr<runtime::RunControl> control,
                                                            DashboardOptions options);
};

} // namespace hemuro::web
