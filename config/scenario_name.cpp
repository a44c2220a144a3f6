#include "config/scenario_name.hpp"

#include "config/limits.hpp"
#include "input/text_file.hpp"

#include <filesystem>

namespace hemuro::config {

namespace {

bool allowed(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
}

} // namespace

std::optional<std::string> unsafe_scenario_name(const std::string& name) {
  const std::string rule = "a scenario name names its output folder: letters, digits, '.', '_' and '-', not starting "
                           "with '.', at most " + std::to_string(limits::max_name_bytes) + " bytes";
  if (name.empty()) return rule + " (got an empty name)";
  if (name.size() > limits::max_name_bytes) return rule + " (got " + std::to_string(name.size()) + " bytes)";
  if (name.front() == '.') return rule + " (got '" + input::printable(name) + "')";
  for (char c : name)
    if (!allowed(c)) return rule + " (got '" + input::printable(name) + "')";
  return std::nullopt;
}

std::string scenario_name_from(const std::string& file) {
  std::string name = std::filesystem::path(file).stem().string();
  for (char& c : name)
    if (!allowed(c)) c = '_';
  if (name.size() > limits::max_name_bytes) name.resize(limits::max_name_bytes);
  if (name.empty() || name.front() == '.') name.insert(name.begin(), 's');
  if (name.size() > limits::max_name_bytes) name.resize(limits::max_name_bytes);
  return name;
}

} // namespace hemuro::config
