#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace hemuro::planning {

// Robot category, used by mission filters and charging-spot compatibility.
enum class Category : std::uint8_t { ugv, uav };

constexpr std::string_view to_string(Category c) { return c == Category::ugv ? "ugv" : "uav"; }

inline std::optional<Category> parse_category(std::string_view text) {
  if (text == "ugv" || text == "UGV") return Category::ugv;
  if (text == "uav" || text == "UAV") return Category::uav;
  return std::nullopt;
}

} // namespace hemuro::planning
