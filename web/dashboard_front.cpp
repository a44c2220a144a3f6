// make_dashboard_server() in the `hemuro` command: from the dashboard module (web/dashboard_module.hpp),
// so that cpp-httplib and OpenSSL are loaded only by a process that serves a dashboard.
#include "web/dashboard_module.hpp"

#include "modules/module.hpp"

namespace hemuro::web {

std::unique_ptr<DashboardServer> make_dashboard_server(Scene scene, std::shared_ptr<EventLog> log,
                                                       std::shared_ptr<runtime::RunControl> control,
                                                       DashboardOptions options) {
  return modules::table<DashboardModule>("dashboard", "the dashboard (cpp-httplib)")
    .make_dashboard_server(std::move(scene), std::move(log), std::move(control), std::move(options));
}

} // namespace hemuro::web
