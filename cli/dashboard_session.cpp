#include "cli/dashboard_session.hpp"

#include "cli/arguments.hpp"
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

web::DashboardOptions DashboardSession::options_of(const WebArgs& args) {
  auto endpoint = web::parse_endpoint(args.listen);
  if (auto* why = std::get_if<std::string>(&endpoint)) throw UsageError("--web " + *why);
  web::DashboardOptions options;
  options.endpoint = std::get<web::Endpoint>(endpoint);
  if (!args.token.empty()) {
    if (auto why = web::token_problem(args.token)) throw UsageError("--web-token " + *why);
    options.token = args.token;
  }
  if (options.token.empty() && !web::is_loopback(options.endpoint.host)) options.token = web::new_token();
  options.intake.rate = args.intake_rate;
  options.intake.burst = std::max(1.0, 5.0 * args.intake_rate);
  options.intake.max_open = args.intake_open;
  return options;
}

DashboardSession::DashboardSession(const WebArgs& args, web::Scene scene, runtime::RunOptions& options)
  : log_(std::make_shared<web::EventLog>()) {
  auto control = std::make_shared<runtime::RunControl>(options.realtime <= 0);
  if (args.paused && !control->pause(true)) throw UsageError("--paused: a real-time run's clock cannot pause");
  start(args, std::move(scene), control);
  // Only once the server listens: nothing to stop if it could not.
  feed_ = std::make_shared<history::LiveFeed>();
  auto gate = dashboard_->gate();
  pump_ = std::make_unique<web::LivePump>(feed_, log_, [gate](const history::Event& e) { gate->observe(e); });
  options.live_feed = feed_;
  options.control = control;
}

DashboardSession::DashboardSession(const WebArgs& args, web::Scene scene, const history::History& history)
  : log_(std::make_shared<web::EventLog>(history.size() + 1)) {
  for (const auto& e : history) log_->append(history::to_json_line(e));
  log_->finish();
  start(args, std::move(scene), nullptr);
}

void DashboardSession::start(const WebArgs& args, web::Scene scene, std::shared_ptr<runtime::RunControl> control) {
  const web::DashboardOptions options = options_of(args);
  dashboard_ = std::make_unique<web::Dashboard>(std::move(scene), log_, std::move(control), options);
  dashboard_->start();
  const auto urls = dashboard_->urls();
  std::printf("Dashboard: %s%s\n", urls.front().c_str(),
              options.token.empty() ? "" : "  (the token is required on every request)");
  for (std::size_t i = 1; i < urls.size(); ++i) std::printf("           %s\n", urls[i].c_str());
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
