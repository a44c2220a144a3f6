#include "config/sweep.hpp"

#include "config/yaml_entry.hpp"

#include <algorithm>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace hemuro::config {

namespace {

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const auto end = text.find(sep, start);
    out.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return out;
    start = end + 1;
  }
}

std::uint64_t parse_seed(const std::string& text, const std::string& whole) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 19)
    throw std::invalid_argument("--seeds " + whole + ": '" + text + "' is not a seed (a whole number >= 0)");
  return std::stoull(text);
}

void check_axes(const Entry& where, const std::vector<SweepAxis>& axes) {
  std::set<std::string> names;
  for (const auto& a : axes) {
    if (!names.insert(a.name).second) where.at(a.name).fail("parameter '" + a.name + "' is swept twice");
    if (a.values.empty()) where.at(a.name).fail("a swept parameter needs at least one value");
  }
}

std::vector<SweepAxis> read_axes(const Entry& e) {
  std::vector<SweepAxis> axes;
  for (const auto& [name, values] : e.members()) axes.push_back({name, values.as_strings()});
  check_axes(e, axes);
  return axes;
}

// `cost: 2.5`, `cost: [robots, rounds]` or `cost: {factor: 2, by: [rounds]}`; every name in `by`
// must be one of `swept` (the axes that apply where the cost does).
SweepCost read_cost(const Entry& e, const std::vector<std::string>& swept) {
  SweepCost cost;
  if (e.is_scalar()) {
    cost.factor = e.in_range(1e-6, 1e9);
    return cost;
  }
  if (e.is_map()) {
    e.only_keys({"factor", "by"});
    if (auto f = e.find("factor")) cost.factor = f->in_range(1e-6, 1e9);
    if (auto by = e.find("by")) cost.by = by->as_strings();
  } else {
    cost.by = e.as_strings();
  }
  for (const auto& name : cost.by)
    if (std::find(swept.begin(), swept.end(), name) == swept.end())
      e.fail("cost by '" + name + "': not a swept parameter here (a cost multiplies swept values)");
  return cost;
}

std::vector<std::string> names_of(const std::vector<SweepAxis>& axes) {
  std::vector<std::string> out;
  for (const auto& a : axes) out.push_back(a.name);
  return out;
}

} // namespace

SweepAxis parse_sweep_axis(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw std::invalid_argument("--sweep " + text + ": expected name=value1,value2,...");
  SweepAxis axis{text.substr(0, eq), split(text.substr(eq + 1), ',')};
  for (const auto& v : axis.values)
    if (v.empty()) throw std::invalid_argument("--sweep " + text + ": an empty value");
  return axis;
}

// The seeds of one batch, whatever ranges they are written as.
constexpr std::size_t max_seeds = 100000;

std::vector<std::uint64_t> parse_seeds(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  for (const auto& part : split(text, ',')) {
    const auto dash = part.find('-');
    if (dash == std::string::npos) {
      seeds.push_back(parse_seed(part, text));
      continue;
    }
    const auto first = parse_seed(part.substr(0, dash), text), last = parse_seed(part.substr(dash + 1), text);
    if (last < first) throw std::invalid_argument("--seeds " + text + ": '" + part + "' runs backwards");
    if (last - first >= max_seeds || seeds.size() + (last - first) >= max_seeds)
      throw std::invalid_argument("--seeds " + text + ": more than " + std::to_string(max_seeds) + " seeds in all");
    for (auto s = first; s <= last; ++s) seeds.push_back(s);
  }
  if (seeds.size() > max_seeds)
    throw std::invalid_argument("--seeds " + text + ": more than " + std::to_string(max_seeds) + " seeds in all");
  std::set<std::uint64_t> seen;
  for (auto s : seeds)
    if (!seen.insert(s).second) throw std::invalid_argument("--seeds " + text + ": seed " + std::to_string(s) + " twice");
  return seeds;
}

Sweep load_sweep_file(const std::string& file) {
  const Entry root = Entry::load_file(file);
  root.only_keys({"runs", "sweep", "seeds", "cost"});
  Sweep sweep;
  if (auto axes = root.find("sweep")) sweep.axes = read_axes(*axes);
  for (const Entry& item : root.at("runs").items()) {
    item.only_keys({"scenario", "sweep", "cost"});
    SweepGroup g;
    std::filesystem::path p = item.at("scenario").as_string();
    if (p.is_relative()) p = std::filesystem::path(file).parent_path() / p;
    g.scenario = p.lexically_normal().string();
    if (!std::filesystem::is_regular_file(g.scenario)) item.at("scenario").fail("no such file '" + g.scenario + "'");
    if (auto axes = item.find("sweep")) g.axes = read_axes(*axes);
    auto swept = names_of(g.axes);
    for (const auto& name : names_of(sweep.axes)) swept.push_back(name);
    if (auto cost = item.find("cost")) g.cost = read_cost(*cost, swept);
    sweep.groups.push_back(std::move(g));
  }
  if (sweep.groups.empty()) root.at("runs").fail("a sweep needs at least one run");
  if (auto cost = root.find("cost")) {
    auto swept = names_of(sweep.axes);
    for (const auto& g : sweep.groups)
      if (!g.cost)
        for (const auto& name : names_of(g.axes)) swept.push_back(name);
    sweep.cost = read_cost(*cost, swept);
  }
  if (auto seeds = root.find("seeds")) {
    try {
      sweep.seeds = parse_seeds(seeds->is_scalar() ? seeds->as_string() : [&] {
        std::string joined;
        for (const auto& s : seeds->as_strings()) joined += (joined.empty() ? "" : ",") + s;
        return joined;
      }());
    } catch (const std::invalid_argument& e) {
      seeds->fail(std::string{e.what()}.substr(std::string{"--seeds "}.size()));
    }
  }
  return sweep;
}

} // namespace hemuro::config
