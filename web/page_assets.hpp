#pragma once
// The page's files (web/page/), embedded in the program at build time: the
// dashboard needs nothing from the network or the disk.

#include <optional>
#include <string_view>

namespace hemuro::web {

struct PageAsset {
  std::string_view content;
  std::string_view type;   // its Content-Type
};

// index.html, app.js, style.css; nullopt for any other name.
std::optional<PageAsset> page_asset(std::string_view name);

} // namespace hemuro::web
