#include "bench/remote_scenario.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

namespace hemuro::bench {

namespace {

constexpr double kPitch = 4.0;  // [m] between robots on the grid (closer, their traffic rules load the world)

std::string point(double x, double y) {
  char text[64];
  std::snprintf(text, sizeof text, "[%.2f, %.2f]", x, y);
  return text;
}

} // namespace

std::filesystem::path write_remote_scenario(const std::filesystem::path& dir, const std::filesystem::path& models_dir,
                                            const RemoteSetup& setup) {
  const auto columns = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(setup.robots))));
  const double side = kPitch * static_cast<double>(columns);
  std::ostringstream y;
  y << "name: bench_remote\nseed: " << setup.seed << "\nworld: {kind: empty}\n";
  y << "models:\n  - " << (models_dir / "generic_ugv.yaml").string() << "\n";
  y << "robots:\n";
  for (std::size_t i = 0; i < setup.robots; ++i)
    y << "  - {name: R" << i << ", model: generic_ugv, start: "
      << point(kPitch * static_cast<double>(i % columns), kPitch * static_cast<double>(i / columns)) << ", battery: 100}\n";
  y << "stations:\n  - {name: S0, position: " << point(-3.0, -3.0) << "}\n";
  y << "  - {name: S1, position: " << point(side + 3.0, side + 3.0) << "}\n";
  y << "missions:\n";
  std::mt19937_64 rng(setup.seed);
  std::uniform_real_distribution<double> where(0.0, side - kPitch);
  for (std::size_t w = 0; w < setup.waves; ++w)
    for (std::size_t j = 0; j < setup.robots; ++j) {
      const double gx = where(rng), gy = where(rng);
      y << "  - {id: W" << w << "-" << j << ", task: measureTemperature, goals: [" << point(gx, gy)
        << "], deadline: 100, owner: S0, at: " << setup.wave_at(w) << "}\n";
    }
  // auction_pace: responsive (a round closes once every robot called has answered; re-offers after 1 s).
  y << "auction:\n  bid_window: 5\n  award_window: 2\n  reoffer_interval: 1\n  close_when_answered: true\n"
    << "  allocator: " << setup.allocator << "\n  offer_to: " << setup.offer_to << "\n";
  y << "status: {period: " << setup.status_period << "}\n";
  y << "noise: {speed: 0, duration: 0}\n";
  y << "run: {max_time: " << setup.wave_at(setup.waves) + 60.0 << "}\n";
  const auto file = dir / "bench_remote.yaml";
  std::ofstream out(file);
  out << y.str();
  if (!out) throw std::runtime_error("cannot write " + file.string());
  return file;
}

std::size_t wave_of(const std::string& mission) {
  if (mission.size() < 2 || mission[0] != 'W') return 0;
  return static_cast<std::size_t>(std::strtoul(mission.c_str() + 1, nullptr, 10));
}

} // namespace hemuro::bench
