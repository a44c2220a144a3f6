#include "runtime/batch_plan.hpp"

#include <algorithm>
#include <charconv>
#include <stdexcept>

namespace hemuro::runtime {

namespace {

// Every combination of the axes' values, the first axis varying slowest.
std::vector<config::ParameterSettings> combinations(const std::vector<config::SweepAxis>& axes) {
  std::vector<config::ParameterSettings> out{{}};
  for (const auto& axis : axes) {
    std::vector<config::ParameterSettings> next;
    for (const auto& partial : out)
      for (const auto& value : axis.values) {
        auto s = partial;
        s[axis.name] = value;
        next.push_back(std::move(s));
      }
    out = std::move(next);
  }
  return out;
}

std::string safe(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-' ||
                    c == '_' || c == '=';
    out += ok ? c : '_';
  }
  return out;
}

double cost_of(const std::optional<config::SweepCost>& cost, const config::ParameterSettings& settings,
               const std::string& scenario) {
  if (!cost) return 1.0;
  double c = cost->factor;
  for (const auto& name : cost->by) {
    const auto it = settings.find(name);
    if (it == settings.end())
      throw std::invalid_argument(scenario + ": the sweep's cost multiplies '" + name + "', which is not swept there");
    double v = 0.0;
    const auto [end, ec] = std::from_chars(it->second.data(), it->second.data() + it->second.size(), v);
    if (ec != std::errc{} || end != it->second.data() + it->second.size() || !(v > 0))
      throw std::invalid_argument(scenario + ": the sweep's cost multiplies " + name + "=" + it->second +
                                  ", which is not a number > 0");
    c *= v;
  }
  return c;
}

} // namespace

std::vector<BatchRun> plan_batch(const config::Sweep& sweep) {
  std::vector<BatchRun> plan;
  for (const auto& group : sweep.groups) {
    auto axes = group.axes;
    for (const auto& common : sweep.axes) {
      bool own = false;
      for (const auto& a : group.axes) own = own || a.name == common.name;
      if (!own) axes.push_back(common);
    }
    const auto& cost = group.cost ? group.cost : sweep.cost;
    for (const auto& settings : combinations(axes)) {
      const double c = cost_of(cost, settings, group.scenario);
      if (sweep.seeds.empty()) plan.push_back({group.scenario, settings, std::nullopt, c});
      for (const auto seed : sweep.seeds) plan.push_back({group.scenario, settings, seed, c});
    }
  }
  return plan;
}

std::filesystem::path run_folder(std::size_t index, std::size_t total, const std::string& scenario,
                                 const config::ParameterSettings& settings, std::uint64_t seed) {
  const std::size_t width = std::max<std::size_t>(3, std::to_string(total).size());
  std::string n = std::to_string(index + 1);
  std::string name = std::string(width - std::min(width, n.size()), '0') + n + "_" + safe(scenario);
  for (const auto& [key, value] : settings) name += "_" + safe(key) + "=" + safe(value);
  name += "_seed=" + std::to_string(seed);
  return std::filesystem::path("runs") / name;
}

} // namespace hemuro::runtime
