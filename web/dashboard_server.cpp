#include "web/dashboard_server.hpp"

namespace hemuro::web {

namespace {

class Served final : public DashboardServer {
public:
  Served(Scene scene, std::shared_ptr<EventLog> log, std::shared_ptr<runtime::RunControl> control, DashboardOptions options)
    : dashboard_(std::move(scene), std::move(log), std::move(control), std::move(options)) {}
  int start() override { return dashboard_.start(); }
  void stop() override { dashboard_.stop(); }
  std::string url() const override { return dashboard_.url(); }
  DashboardCounters counters() const override { return dashboard_.counters(); }

private:
  Dashboard dashboard_;
};

} // namespace

std::unique_ptr<DashboardServer> make_dashboard_server(Scene scene, std::shared_ptr<EventLog> log,
                                                       std::shared_ptr<runtime::RunControl> control,
                                                       DashboardOptions options) {
  return std::make_unique<Served>(std::move(scene), std::move(log), std::move(control), std::move(options));
}

} // namespace hemuro::web
