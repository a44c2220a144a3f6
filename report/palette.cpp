#include "report/palette.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace hemuro::report::colours {

std::vector<std::pair<std::string, std::string>> states() {
  return {{"travel", travel},       {"task", task},         {"charging", charging},
          {"charging_frame", charging_frame}, {"idle", idle}, {"running", running},
          {"completed", completed}, {"given_back", given_back}, {"emergency", emergency},
          {"waited", waited},       {"near_miss", near_miss}};
}

std::string robot(std::size_t i) {
  static const std::array<const char*, 12> first{"#1f77b4", "#ff7f0e", "#9467bd", "#8c564b", "#17becf", "#bcbd22",
                                                 "#393b79", "#e377c2", "#7f7f7f", "#8c6d31", "#5254a3", "#d6616b"};
  if (i < first.size()) return first[i];
  // Beyond: hues spread by the golden ratio over those that are no state's (no reds, no greens),
  // at three lightnesses in turn.
  const double u = std::fmod(static_cast<double>(i) * 0.6180339887498949, 1.0) * 260.0;
  const double hue = u < 70.0 ? 20.0 + u : 150.0 + (u - 70.0);
  const double s = 0.6, l = std::array<double, 3>{0.38, 0.5, 0.62}[i % 3];
  auto channel = [&](double n) {
    const double k = std::fmod(n + hue / 30.0, 12.0);
    const double a = s * std::min(l, 1 - l);
    return static_cast<int>(std::lround(255 * (l - a * std::max(-1.0, std::min({k - 3, 9 - k, 1.0})))));
  };
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", channel(0), channel(8), channel(4));
  return text;
}

std::string dashes(std::size_t k) {
  static const std::array<const char*, 4> patterns{"", "8 4", "3 3", "12 3 3 3"};
  return patterns[k % patterns.size()];
}

} // namespace hemuro::report::colours
