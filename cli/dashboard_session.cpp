#include "cli/dashboard_session.hpp"

#include "history/jsonl.hpp"

#include <csignal>
#include <cstdio>
#include <stdexcept>
#include <thread>

namespace hemuro::cli {

namespace {

volatile std::sig_atomic_t interrupted = 0;
extern "C" void on_interrupt(int) { interrupted = 1; }

} // namespace

DashboardSession::DashboardSession(const WebArgs& args, web::Scene scene, runtime::RunOptions& options)
  : feed_(std::make_shared<history::LiveFeed>()), log_(std::make_shared<web::EventLog>()) {
  auto control = std::make_shared<runtime::RunControl>(options.realtime <= 0);
  if (args.paused && !control->pause(true)) throw std::invalid_argument("--paused: a real-time run's clock cannot pause");
  options.live_feed = feed_;
  options.control = control;
  pump_ = std::make_unique<web::LivePump>(feed_, log_);
  start(args, std::move(scene), control);
}

DashboardSession::DashboardSession(const WebArgs& args, web::Scene scene, const history::History& history)
  : log_(std::make_shared<web::EventLog>(history.size() + 1)) {
  for (const auto& e : history) log_->append(history::to_json_line(e));
  log_->finish();
  start(args, std::move(scene), nullptr);
}

void DashboardSession::start(const WebArgs& args, web::Scene scene, std::shared_ptr<runtime::RunControl> control) {
  auto endpoint = web::parse_endpoint(args.listen);
  if (auto* why = std::get_if<std::string>(&endpoint)) throw std::invalid_argument("--web " + *why);
  web::DashboardOptions options;
  options.endpoint = std::get<web::Endpoint>(endpoint);
  options.token = args.token;
  if (options.token.empty() && !web::is_loopback(options.endpoint.host)) options.token = web::new_token();
  try {
    dashboard_ = web::make_dashboard_server(std::move(scene), log_, std::move(control), options);
    dashboard_->start();
  } catch (...) {
    if (feed_) feed_->close();  // the pump ends with it
    throw;
  }
  std::printf("Dashboard: %s%s\n", dashboard_->url().c_str(),
              options.token.empty() ? "" : "  (the token is required on every request)");
  std::fflush(stdout);
}

DashboardSession::~DashboardSession() {
  if (feed_) feed_->close();  // a run that threw before its end
  pump_.reset();
  if (dashboard_) dashboard_->stop();
}

void DashboardSession::linger(double seconds) {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  if (seconds != 0) {
    std::printf("Dashboard still serving the finished run at %s%s\n", dashboard_->url().c_str(),
                seconds < 0 ? " (Ctrl-C to quit)" : "");
    std::fflush(stdout);
  }
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds < 0 ? 1e9 : seconds);
  while (!interrupted && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

} // namespace hemuro::cli
