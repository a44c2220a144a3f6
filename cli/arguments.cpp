#include "cli/arguments.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace hemuro::cli {

namespace {

constexpr double min_wall_seconds_per_step = 0.0005;

} // namespace

std::uint64_t parse_seed(const std::string& text) {
  std::uint64_t seed = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), seed);
  if (text.empty() || ec != std::errc{} || end != text.data() + text.size())
    throw UsageError("--seed: expected an integer from 0 to 18446744073709551615, got '" + text + "'");
  return seed;
}

double parse_realtime(const std::string& text) {
  if (text.empty()) return 1.0;
  double factor = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), factor);
  if (ec == std::errc::result_out_of_range)
    throw UsageError("--realtime: '" + text + "' is out of range (a finite factor > 0)");
  if (ec != std::errc{} || end != text.data() + text.size())
    throw UsageError("--realtime: expected a factor (simulated seconds per wall second), got '" + text + "'");
  if (!std::isfinite(factor) || !(factor > 0))
    throw UsageError("--realtime needs a finite factor > 0, got '" + text + "'");
  return factor;
}

double max_realtime(double rate_hz) { return 1.0 / (min_wall_seconds_per_step * rate_hz); }

} // namespace hemuro::cli
