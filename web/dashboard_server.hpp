#pragma once
// The dashboard's server (dashboard.hpp) behind an interface, so that the `hemuro` command opens
// cpp-httplib, and the OpenSSL it links, only when it serves a dashboard: from the dashboard module
// (dashboard_module.hpp, modules/module.hpp) through dashboard_front.cpp.

#include "web/dashboard.hpp"

#include <memory>
#include <string>

namespace hemuro::web {

class DashboardServer {
public:
  virtual ~DashboardServer() = default;
  virtual int start() = 0;  // as Dashboard's
  virtual void stop() = 0;
  virtual std::string url() const = 0;
  virtual DashboardCounters counters() const = 0;
};

// A Dashboard (control: null for a replay).
std::unique_ptr<DashboardServer> make_dashboard_server(Scene scene, std::shared_ptr<EventLog> log,
                                                       std::shared_ptr<runtime::RunControl> control,
                                                       DashboardOptions options);

} // namespace hemuro::web
