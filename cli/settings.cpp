#include "cli/settings.hpp"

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
  for (const auto& p : parameters) line += (line.empty() ? "" : " ") + p.decl.name + "=" + p.value;
  return line;
}

} // namespace hemuro::cli
