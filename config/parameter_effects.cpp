#include "config/parameter_effects.hpp"

namespace hemuro::config {

namespace {

std::string where(const Entry& e) { return e.file() + (e.line() > 0 ? ":" + std::to_string(e.line()) : ""); }

const Parameter* find(const std::vector<Parameter>& parameters, const std::string& name) {
  for (const auto& p : parameters)
    if (p.decl.name == name) return &p;
  return nullptr;
}

// The parameters that the option a choice stands at sets, and that the command line left to it.
std::vector<std::string> set_by(const Parameter& choice, const std::vector<Parameter>& parameters) {
  std::vector<std::string> out;
  auto sets = choice.decl.sets.find(choice.value);
  if (sets == choice.decl.sets.end()) return out;
  for (const auto& [target, value] : sets->second)
    if (const Parameter* t = find(parameters, target); t && !t->from_command_line) out.push_back(target);
  return out;
}

std::string listed(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// A count (robot_count, mission_rounds) that came from a parameter: " (the parameter 'robots' = 2; ...)".
std::string from_parameter(const std::set<std::string>& refs, const std::vector<Parameter>& parameters,
                           std::size_t wanted) {
  for (const auto& name : refs)
    if (const Parameter* p = find(parameters, name)) {
      std::string note = "; it is $" + name + ", the parameter '" + name + "' = " + p->value;
      if (!p->decl.max || *p->decl.max >= static_cast<double>(wanted))
        note += ": --set " + name + "=" + std::to_string(wanted) + " takes them all";
      else
        note += ", at most " + show_number(*p->decl.max);
      return note;
    }
  return "";
}

} // namespace

void mark_parameters_in_effect(std::vector<Parameter>& parameters, const std::set<std::string>& used) {
  for (auto& p : parameters) p.in_effect = used.count(p.decl.name) > 0;
  for (auto& p : parameters) {
    if (p.in_effect || p.decl.type != ParameterType::choice) continue;
    for (const auto& target : set_by(p, parameters))
      if (const Parameter* t = find(parameters, target); t && used.count(t->decl.name)) p.in_effect = true;
  }
}

std::vector<ConfigError> unused_parameter_warnings(const std::vector<Parameter>& parameters, const std::vector<Layer>& layers,
                                                   const std::map<std::string, Entry>& resolved) {
  std::vector<ConfigError> out;
  for (const auto& p : parameters) {
    if (p.in_effect) continue;
    const std::string& name = p.decl.name;
    std::string message = (p.from_command_line ? "--set " + name + "=" + p.value + ": " : std::string{}) + "parameter '" +
                          name + "' has no effect: no entry of the scenario uses $" + name;
    if (p.decl.type == ParameterType::choice && !p.decl.sets.empty()) {
      std::vector<std::string> all;
      if (auto sets = p.decl.sets.find(p.value); sets != p.decl.sets.end())
        for (const auto& [target, value] : sets->second) all.push_back(target);
      const auto targets = set_by(p, parameters);
      if (all.empty()) message += ", and its option '" + p.value + "' sets no parameter";
      else if (targets.empty()) message += ", and the command line sets what its option '" + p.value + "' sets (" + listed(all) + ")";
      else message += ", nor one of those its option '" + p.value + "' sets (" + listed(targets) + ")";
    }
    for (const auto& layer : layers)
      for (const auto& [section, entry] : layer.sections) {
        auto final_entry = resolved.find(section);
        if (section == "parameters" || final_entry == resolved.end() || final_entry->second.file() == layer.file) continue;
        if (!referenced_parameters(entry).count(name)) continue;
        message += "; " + layer.file + "'s " + section + ": section used it, and " + where(final_entry->second) +
                   " replaces that section";
      }
    out.emplace_back(p.decl.file, p.decl.line, "parameters." + name, message);
  }
  return out;
}

std::vector<ConfigError> override_warnings(const std::map<std::string, Entry>& resolved,
                                           const std::map<std::string, std::set<std::string>>& references,
                                           const std::vector<Parameter>& parameters, std::size_t robots_listed,
                                           long long robot_count, std::size_t missions_listed, long long rounds) {
  std::vector<ConfigError> out;
  const auto refs = [&](const char* section) {
    auto it = references.find(section);
    return it == references.end() ? std::set<std::string>{} : it->second;
  };
  auto robots = resolved.find("robots");
  auto count = resolved.find("robot_count");
  if (robots != resolved.end() && count != resolved.end() && robots->second.file() != count->second.file() &&
      robot_count < static_cast<long long>(robots_listed))
    out.emplace_back(robots->second.file(), robots->second.line(), "robots",
                     "lists " + std::to_string(robots_listed) + " robots, but robot_count: " + std::to_string(robot_count) +
                       " in " + where(count->second) + " keeps the first " + std::to_string(robot_count) +
                       from_parameter(refs("robot_count"), parameters, robots_listed));
  auto missions = resolved.find("missions");
  auto repeat = resolved.find("mission_rounds");
  if (missions != resolved.end() && repeat != resolved.end() && missions->second.file() != repeat->second.file() &&
      rounds > 1)
    out.emplace_back(missions->second.file(), missions->second.line(), "missions",
                     "lists " + std::to_string(missions_listed) + " missions, and mission_rounds: " + std::to_string(rounds) +
                       " in " + where(repeat->second) + " repeats them: " +
                       std::to_string(missions_listed * static_cast<std::size_t>(rounds)) + " missions" +
                       from_parameter(refs("mission_rounds"), parameters, 1));
  return out;
}

} // namespace hemuro::config
