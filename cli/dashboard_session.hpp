#pragma once
// The dashboard as the CLI runs it: for `hemuro run --web`, the live feed, the
// run control, the pump and the server around one run; for `hemuro serve`, the
// server over a finished run's history. Everything the options say is checked
// before anything starts (a malformed --web or --web-token exits 1 at once), and
// the server binds before any thread starts (a taken port exits 1 at once).
// Prints the address (with the token where one is needed; every address of the
// host for a wildcard one) and, after the run, serves until interrupted or the
// linger time has passed.

#include "cli/commands.hpp"
#include "history/live_feed.hpp"
#include "runtime/run.hpp"
#include "web/dashboard.hpp"
#include "web/live_pump.hpp"

#include <memory>

namespace hemuro::cli {

class DashboardSession {
public:
  // The dashboard's options from the command line's; throws UsageError naming the option that is wrong.
  static web::DashboardOptions options_of(const WebArgs& args);

  // A live run's: binds, wires `options` (live_feed, control) and starts serving. Throws on a bad
  // option or when it cannot bind, before any thread has started.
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
  std::unique_ptr<web::Dashboard> dashboard_;
  std::unique_ptr<web::LivePump> pump_;
};

} // namespace hemuro::cli
