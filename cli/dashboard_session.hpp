#pragma once
// The dashboard as the CLI runs it: for `hemuro run --web`, the live feed, the
// run control, the pump and the server around one run; for `hemuro serve`, the
// server over a finished run's history. Prints the address (with the token
// where one is needed) and, after the run, serves until interrupted or the
// linger time has passed.

#include "cli/commands.hpp"
#include "history/live_feed.hpp"
#include "runtime/run.hpp"
#include "web/dashboard_server.hpp"
#include "web/live_pump.hpp"

#include <memory>

namespace hemuro::cli {

class DashboardSession {
public:
  // A live run's: wires `options` (live_feed, control) and starts serving. Throws on a bad endpoint.
  DashboardSession(const WebArgs& args, web::Scene scene, runtime::RunOptions& options);
  // A replay's, over `history` (already complete).
  DashboardSession(const WebArgs& args, web::Scene scene, const history::History& history);
  ~DashboardSession();

  // Serves until SIGINT or SIGTERM, or `linger` seconds (< 0: no limit).
  void linger(double seconds);

private:
  void start(const WebArgs& args, web::Scene scene, std::shared_ptr<runtime::RunControl> control);

  std::shared_ptr<history::LiveFeed> feed_;
  std::shared_ptr<web::EventLog> log_;
  std::unique_ptr<web::LivePump> pump_;
  std::unique_ptr<web::DashboardServer> dashboard_;
};

} // namespace hemuro::cli
