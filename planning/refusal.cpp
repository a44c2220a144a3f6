#include "planning/refusal.hpp"

#include <array>

namespace hemuro::planning {

namespace {
constexpr std::array<std::string_view, 6> refusal_kind_names{"incapable", "unreachable", "battery",
                                                              "deadline",  "busy",        "other"};
static_assert(static_cast<std::size_t>(RefusalKind::other) + 1 == refusal_kind_names.size());
} // namespace

std::string_view to_string(RefusalKind kind) { return refusal_kind_names[static_cast<std::size_t>(kind)]; }

std::optional<RefusalKind> parse_refusal_kind(std::string_view text) {
  for (std::size_t i = 0; i < refusal_kind_names.size(); ++i)
    if (refusal_kind_names[i] == text) return static_cast<RefusalKind>(i);
  return std::nullopt;
}

} // namespace hemuro::planning
