#include "config/fault_schedule.hpp"

#include "config/limits.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

namespace hemuro::config {

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::optional<double> parse_number(const std::string& text) {
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc{} || end != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

bool contains(const std::vector<std::string>& xs, const std::string& x) {
  return std::find(xs.begin(), xs.end(), x) != xs.end();
}

constexpr std::string_view modules[] = {"executor", "bidder", "battery", "reporter"};

} // namespace

std::string_view to_string(FaultSpec::Kind kind) {
  switch (kind) {
    case FaultSpec::Kind::crash: return "crash";
    case FaultSpec::Kind::kill: return "kill";
    case FaultSpec::Kind::mute: return "mute";
    case FaultSpec::Kind::stall: return "stall";
    case FaultSpec::Kind::drain: return "drain";
  }
  return "?";
}

std::string describe(const FaultSpec& f) {
  const std::string owner_suffix = "/owner";
  const bool owner = f.target.size() > owner_suffix.size() &&
                     f.target.compare(f.target.size() - owner_suffix.size(), owner_suffix.size(), owner_suffix) == 0;
  std::string verb{to_string(f.kind)};
  std::string target = f.target;
  if (owner && (f.kind == FaultSpec::Kind::crash || f.kind == FaultSpec::Kind::kill)) {
    verb += "-owner";
    target = f.target.substr(0, f.target.size() - owner_suffix.size());
  }
  std::string out = verb + " " + target + " at " + number(f.at);
  if (f.kind == FaultSpec::Kind::stall || (f.kind == FaultSpec::Kind::mute && f.duration > 0))
    out += " for " + number(f.duration);
  if (f.kind == FaultSpec::Kind::drain) out += " by " + number(f.amount);
  return out;
}

std::variant<FaultSpec, std::string> parse_fault(std::string_view text) {
  std::istringstream in{std::string{text}};
  std::vector<std::string> w;
  for (std::string word; in >> word;) w.push_back(word);
  const std::string usage = "expected '<crash|kill|crash-owner|kill-owner|mute|stall|drain> TARGET at T "
                            "[for D] [by P]', got '" + std::string{text} + "'";
  if (w.size() < 4 || w[2] != "at") return usage;
  FaultSpec f;
  std::string verb = w[0];
  bool owner = false;
  if (verb == "crash-owner" || verb == "kill-owner") {
    owner = true;
    verb = verb.substr(0, verb.find('-'));
  }
  if (verb == "crash") f.kind = FaultSpec::Kind::crash;
  else if (verb == "kill") f.kind = FaultSpec::Kind::kill;
  else if (verb == "mute") f.kind = FaultSpec::Kind::mute;
  else if (verb == "stall") f.kind = FaultSpec::Kind::stall;
  else if (verb == "drain") f.kind = FaultSpec::Kind::drain;
  else return "unknown fault '" + w[0] + "' (known: crash, kill, crash-owner, kill-owner, mute, stall, drain)";
  f.target = owner ? w[1] + "/owner" : w[1];
  const auto at = parse_number(w[3]);
  if (!at || *at < 0 || *at > limits::max_seconds)
    return "the time of '" + std::string{text} + "' must be a number of seconds from 0 to " + number(limits::max_seconds);
  f.at = *at;
  for (std::size_t i = 4; i < w.size(); i += 2) {
    if (i + 1 >= w.size()) return usage;
    const auto v = parse_number(w[i + 1]);
    if (!v || *v <= 0 || *v > limits::max_seconds)
      return "'" + w[i] + " " + w[i + 1] + "' needs a positive number of at most " + number(limits::max_seconds);
    if (w[i] == "for" && (f.kind == FaultSpec::Kind::mute || f.kind == FaultSpec::Kind::stall)) f.duration = *v;
    else if (w[i] == "by" && f.kind == FaultSpec::Kind::drain) f.amount = std::min(*v, 100.0);
    else return "'" + w[i] + "' does not apply to " + std::string{to_string(f.kind)} + ": " + usage;
  }
  if (f.kind == FaultSpec::Kind::stall && f.duration <= 0) return "stall needs 'for SECONDS': " + usage;
  if (f.kind == FaultSpec::Kind::drain && f.amount <= 0) return "drain needs 'by PERCENT': " + usage;
  return f;
}

std::optional<std::string> check_target(const FaultSpec& f, const FaultTargets& t) {
  const std::string& x = f.target;
  const bool robot = contains(t.robots, x);
  switch (f.kind) {
    case FaultSpec::Kind::mute:
    case FaultSpec::Kind::stall:
    case FaultSpec::Kind::drain:
      if (!robot) return std::string{to_string(f.kind)} + " needs a robot, and there is none named '" + x + "'";
      return std::nullopt;
    case FaultSpec::Kind::crash:
    case FaultSpec::Kind::kill: break;
  }
  if (robot || contains(t.stations, x) || contains(t.spots, x) || x == "directory" || x == "logger") return std::nullopt;
  if (const auto slash = x.rfind('/'); slash != std::string::npos) {
    const std::string agent = x.substr(0, slash), part = x.substr(slash + 1);
    if (part == "owner") {
      if (contains(t.owners, agent)) return std::nullopt;
      return "'" + agent + "' owns no missions, so it has no mission owner to " + std::string{to_string(f.kind)};
    }
    if (contains(t.robots, agent) && std::find(std::begin(modules), std::end(modules), part) != std::end(modules))
      return std::nullopt;
  }
  return "nothing named '" + x + "' to " + std::string{to_string(f.kind)} +
         " (robots, ROBOT/executor|bidder|battery|reporter, stations, STATION/SPOT, AGENT/owner, directory, logger)";
}

FaultSchedule random_schedule(std::uint64_t seed, const FaultTargets& t, const ChaosOptions& o) {
  std::mt19937_64 rng(seed * 0x9e3779b97f4a7c15ull + 0x1234567ull);
  auto unit = [&] { return std::uniform_real_distribution<double>(0.0, 1.0)(rng); };
  auto pick = [&](const std::vector<std::string>& xs) { return xs[static_cast<std::size_t>(unit() * xs.size()) % xs.size()]; };
  auto round_to = [](double v, double step) { return std::round(v / step) * step; };
  FaultSchedule s;
  const int n = 1 + static_cast<int>(unit() * o.max_faults) % std::max(1, o.max_faults);
  for (int i = 0; i < n; ++i) {
    FaultSpec f;
    f.at = round_to(1.0 + unit() * std::max(1.0, o.horizon - 1.0), 0.1);
    const double k = unit();
    if (k < 0.25 && !t.robots.empty()) {
      f.kind = unit() < 0.5 ? FaultSpec::Kind::crash : FaultSpec::Kind::kill;
      f.target = pick(t.robots);
    } else if (k < 0.37 && !t.robots.empty()) {
      f.kind = unit() < 0.5 ? FaultSpec::Kind::crash : FaultSpec::Kind::kill;
      f.target = pick(t.robots) + "/" + std::string{modules[static_cast<std::size_t>(unit() * 4) % 4]};
    } else if (k < 0.5 && !t.owners.empty()) {
      f.kind = unit() < 0.5 ? FaultSpec::Kind::crash : FaultSpec::Kind::kill;
      f.target = pick(t.owners) + "/owner";
    } else if (k < 0.58 && !t.stations.empty()) {
      f.kind = unit() < 0.5 ? FaultSpec::Kind::crash : FaultSpec::Kind::kill;
      f.target = unit() < 0.5 || t.spots.empty() ? pick(t.stations) : pick(t.spots);
    } else if (k < 0.66) {
      f.kind = unit() < 0.5 ? FaultSpec::Kind::crash : FaultSpec::Kind::kill;
      f.target = unit() < 0.5 ? "directory" : "logger";
    } else if (k < 0.76 && !t.robots.empty()) {
      f.kind = FaultSpec::Kind::mute;
      f.target = pick(t.robots);
      f.duration = round_to(5.0 + unit() * 55.0, 0.1);
    } else if (k < 0.88 && !t.robots.empty()) {
      f.kind = FaultSpec::Kind::stall;
      f.target = pick(t.robots);
      f.duration = round_to(5.0 + unit() * 55.0, 0.1);
    } else if (!t.robots.empty()) {
      f.kind = FaultSpec::Kind::drain;
      f.target = pick(t.robots);
      f.amount = round_to(5.0 + unit() * 35.0, 0.1);
    } else {
      continue;
    }
    s.faults.push_back(f);
  }
  std::stable_sort(s.faults.begin(), s.faults.end(), [](const FaultSpec& a, const FaultSpec& b) { return a.at < b.at; });
  if (unit() < o.link_faults) {
    auto r = [&](double hi, double step) { return round_to(unit() * hi, step); };
    s.link.drop = r(0.05, 0.001);
    s.link.delay = r(0.5, 0.01);
    s.link.duplicate = r(0.02, 0.001);
    s.link.reorder = r(0.05, 0.001);
  }
  return s;
}

} // namespace hemuro::config
