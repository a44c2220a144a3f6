// Chaos campaigns: how many random fault schedules per second a campaign
// checks, on the empty world and in the hospital.

#include "runtime/chaos.hpp"
#include "runtime/prepared_run.hpp"

#include <cstdio>
#include <string>

using namespace hemuro;

namespace {

void campaign(const char* name, const std::string& scenario, std::size_t runs) {
  const auto run = runtime::prepare_run(std::string{HEMURO_SOURCE_DIR} + "/scenarios/" + scenario);
  runtime::ChaosOptions o;
  o.runs = runs;
  o.seed = 42;
  const double makespan = runtime::undisturbed_makespan(run);
  o.schedules.horizon = makespan;
  o.expires_after = 3.0 * makespan + 300.0;
  const auto r = runtime::run_chaos(run, o);
  std::uint64_t faults = 0;
  for (const auto& [kind, n] : r.faults_by_kind)
    if (kind.rfind("link_", 0) != 0) faults += n;
  std::printf("%s_schedules_per_second %.1f 1/s\n", name, static_cast<double>(r.runs) / r.wall_s);
  std::printf("%s_faults_per_schedule %.2f\n", name, static_cast<double>(faults) / static_cast<double>(r.runs));
  std::printf("%s_violations %zu\n", name, r.violations);
}

} // namespace

int main() {
  campaign("empty", "empty.yaml", 400);
  campaign("hospital", "hospital.yaml", 40);
  // The headline figure: the empty world's campaign again, as `schedules_per_second`.
  const auto run = runtime::prepare_run(std::string{HEMURO_SOURCE_DIR} + "/scenarios/empty.yaml");
  runtime::ChaosOptions o;
  o.runs = 400;
  o.seed = 7;
  o.schedules.horizon = runtime::undisturbed_makespan(run);
  o.expires_after = 3.0 * o.schedules.horizon + 300.0;
  const auto r = runtime::run_chaos(run, o);
  std::printf("schedules_per_second %.1f 1/s\n", static_cast<double>(r.runs) / r.wall_s);
  return r.violations == 0 ? 0 : 1;
}
