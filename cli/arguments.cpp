#include "cli/arguments.hpp"

#include <algorithm>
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

namespace {

// Optimal string alignment distance (Damerau-Levenshtein without repeated edits of a substring).
std::size_t edits(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

} // namespace

std::string nearest_name(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_edits = 3;
  for (const auto& c : candidates) {
    const std::size_t e = edits(word, c);
    const bool prefix = !word.empty() && (c.rfind(word, 0) == 0 || word.rfind(c, 0) == 0);
    if (e < best_edits || (prefix && best.empty())) {
      best = c;
      best_edits = std::min(e, best_edits);
    }
  }
  return best;
}

std::string unknown_subcommand(const std::string& word, const std::vector<std::string>& subcommands) {
  const std::string near = nearest_name(word, subcommands);
  if (!near.empty()) return "unknown subcommand '" + word + "' (did you mean '" + near + "'?)";
  std::string all;
  for (const auto& s : subcommands) all += (all.empty() ? "" : ", ") + s;
  return "unknown subcommand '" + word + "' (the subcommands: " + all + ")";
}

} // namespace hemuro::cli
