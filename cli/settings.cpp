#include "cli/settings.hpp"

#include <spdlog/spdlog.h>

#include <stdexcept>

namespace hemuro::cli {

config::ParameterSettings parse_settings(const Settings& settings) {
  config::ParameterSettings out;
  for (const auto& text : settings) {
    std::pair<std::string, std::string> kv;
    try {
      kv = config::parse_setting(text);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string{"--set "} + e.what());
    }
    if (!out.emplace(kv.first, kv.second).second)
      throw std::invalid_argument("--set " + text + ": parameter '" + kv.first + "' is set twice");
  }
  return out;
}

std::string parameter_line(const std::vector<config::Parameter>& parameters) {
  std::string line;
  for (const auto& p : parameters)
    if (p.in_effect) line += (line.empty() ? "" : " ") + p.decl.name + "=" + p.value;
  return line;
}

void refuse_warnings_if_strict(const config::Scenario& scenario, bool strict) {
  if (!strict || scenario.warnings.empty()) return;
  const auto& w = scenario.warnings.front();
  throw config::ConfigError(w.file(), w.line(), w.entry(),
                            w.message() + " (--strict: " + std::to_string(scenario.warnings.size()) + " warning" +
                              (scenario.warnings.size() == 1 ? "" : "s") + " in all)");
}

void report_scenario_warnings(const config::Scenario& scenario, bool strict) {
  refuse_warnings_if_strict(scenario, strict);
  for (const auto& w : scenario.warnings) spdlog::warn("{}", w.what());
}

} // namespace hemuro::cli
