#include "user_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <stdexcept>

namespace hemuro::bench {

namespace fs = std::filesystem;

namespace {

constexpr double spacing = 10.0;  // [m] between robots on the square

// A uniform double in [0, 1) from the generator's bits (the same on every standard library).
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

std::string xy(double x, double y) {
  char text[64];
  std::snprintf(text, sizeof text, "[%.2f, %.2f]", x, y);
  return text;
}

std::string numbered(char prefix, std::size_t i, std::size_t total) {
  const std::string n = std::to_string(i + 1);
  const std::size_t width = std::to_string(total).size();
  return std::string(1, prefix) + std::string(width - std::min(width, n.size()), '0') + n;
}

} // namespace

std::string user_scenario_name(const UserScenario& u) {
  return "user_" + std::to_string(u.robots) + "x" + std::to_string(u.missions);
}

void write_user_scenario(const UserScenario& u, const fs::path& file, const fs::path& models_dir) {
  if (u.robots == 0 || u.missions == 0 || u.owners == 0) throw std::invalid_argument("a user scenario needs robots, missions and owners");
  const std::size_t per_row = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(u.robots))));
  const double side = spacing * static_cast<double>(per_row);
  const std::size_t stations = std::max(u.owners, u.robots / 10);
  const std::size_t station_row = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(stations))));
  std::mt19937_64 rng(u.seed);
  std::ofstream out(file);
  out << "# " << u.robots << " generic UGVs on a " << side << " m square, " << stations << " stations, " << u.owners
      << " of them offering " << u.missions << " missions\n# arriving over " << u.arrivals_s
      << " s; every other setting is hemuro's default. Written by bench_scale --write.\n"
      << "name: " << user_scenario_name(u) << "\nworld: {kind: empty}\nmodels:\n  - "
      << fs::absolute(models_dir / "generic_ugv.yaml").lexically_normal().string() << "\nrobots:\n";
  for (std::size_t i = 0; i < u.robots; ++i) {
    const double x = spacing * (static_cast<double>(i % per_row) + 0.5), y = spacing * (static_cast<double>(i / per_row) + 0.5);
    out << "  - {name: " << numbered('R', i, u.robots) << ", model: generic_ugv, start: " << xy(x, y) << "}\n";
  }
  out << "stations:\n";
  const double pitch = side / static_cast<double>(station_row);
  for (std::size_t i = 0; i < stations; ++i) {
    const double x = pitch * (static_cast<double>(i % station_row) + 0.5), y = pitch * (static_cast<double>(i / station_row) + 0.25);
    out << "  - {name: " << numbered('S', i, stations) << ", position: " << xy(x, y) << "}\n";
  }
  out << "missions:\n";
  for (std::size_t i = 0; i < u.missions; ++i) {
    const double kind = unit(rng);
    const double gx = unit(rng) * side, gy = unit(rng) * side;
    const double at = unit(rng) * u.arrivals_s;
    std::string task = "inspectPlace", goals = "[" + xy(gx, gy);
    if (kind >= 0.4 && kind < 0.7) {
      task = "measureTemperature";
    } else if (kind >= 0.7) {
      task = kind < 0.9 ? "deliverSmallSample" : "deliverBigSample";
      const double dx = (unit(rng) - 0.5) * 40.0, dy = (unit(rng) - 0.5) * 40.0;
      goals += ", " + xy(std::clamp(gx + dx, 0.0, side), std::clamp(gy + dy, 0.0, side));
    }
    char at_text[32];
    std::snprintf(at_text, sizeof at_text, "%.2f", at);
    out << "  - {id: " << numbered('M', i, u.missions) << ", task: " << task << ", goals: " << goals
        << "], deadline: " << u.deadline_s << ", at: " << at_text << ", owner: " << numbered('S', i % u.owners, stations)
        << "}\n";
  }
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

} // namespace hemuro::bench
