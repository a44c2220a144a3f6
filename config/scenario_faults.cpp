#include "config/scenario_faults.hpp"

#include <set>

namespace hemuro::config {

void read_faults(const Entry& e, Scenario& s) {
  e.only_keys({"schedule", "drop", "delay", "duplicate", "reorder"});
  if (auto list = e.find("schedule"))
    for (const Entry& item : list->items()) {
      auto parsed = parse_fault(item.as_string());
      if (auto* why = std::get_if<std::string>(&parsed)) item.fail(*why);
      s.faults.faults.push_back(std::get<FaultSpec>(parsed));
      s.fault_entries.push_back({item.path(), item.line()});
    }
  if (auto v = e.find("drop")) s.faults.link.drop = v->in_range(0, 1);
  if (auto v = e.find("delay")) s.faults.link.delay = v->in_range(0, 60);
  if (auto v = e.find("duplicate")) s.faults.link.duplicate = v->in_range(0, 1);
  if (auto v = e.find("reorder")) s.faults.link.reorder = v->in_range(0, 1);
}

namespace {

void read_intensity(const Entry& e, SupervisionParams::Intensity& i) {
  e.only_keys({"restarts", "period"});
  if (auto v = e.find("restarts")) i.restarts = static_cast<int>(v->in_range(0, 10000));
  if (auto v = e.find("period")) i.period = v->duration();
}

} // namespace

void read_supervision(const Entry& e, Scenario& s) {
  e.only_keys({"restart_delay", "scenario", "services", "stations", "fleet", "owners"});
  auto& p = s.supervision;
  if (auto v = e.find("restart_delay")) p.restart_delay = v->in_range(0, 3600);
  if (auto v = e.find("scenario")) read_intensity(*v, p.scenario);
  if (auto v = e.find("services")) read_intensity(*v, p.services);
  if (auto v = e.find("stations")) read_intensity(*v, p.stations);
  if (auto v = e.find("fleet")) read_intensity(*v, p.fleet);
  if (auto v = e.find("owners")) read_intensity(*v, p.owners);
}

FaultTargets fault_targets(const Scenario& s) {
  FaultTargets t;
  for (const auto& r : s.robots) t.robots.push_back(r.name);
  for (const auto& st : s.stations) {
    t.stations.push_back(st.name);
    for (const auto& spot : st.spots) t.spots.push_back(st.name + "/" + spot.spec.name);
  }
  std::set<std::string> owners;
  for (const auto& m : s.missions) owners.insert(m.owner);
  t.owners.assign(owners.begin(), owners.end());
  return t;
}

void check_fault_targets(const Scenario& s) {
  const FaultTargets targets = fault_targets(s);
  for (std::size_t i = 0; i < s.faults.faults.size(); ++i)
    if (auto why = check_target(s.faults.faults[i], targets)) {
      const auto& where = i < s.fault_entries.size() ? s.fault_entries[i] : FaultEntry{"faults", 0};
      throw ConfigError(s.file, where.line, where.entry, *why);
    }
}

} // namespace hemuro::config
