#include "physics/assets/collada_fix.hpp"

#include <cctype>

namespace hemuro::physics {

std::size_t strip_collada_color_whitespace(std::string& xml) {
  std::size_t changed = 0, at = 0;
  std::string out;
  std::size_t copied = 0;
  while ((at = xml.find("<color", at)) != std::string::npos) {
    const std::size_t after_name = at + 6;
    if (after_name >= xml.size()) break;
    const char next = xml[after_name];
    if (next != '>' && !std::isspace(static_cast<unsigned char>(next))) {
      at = after_name;
      continue;
    }
    const std::size_t close = xml.find('>', after_name);
    if (close == std::string::npos) break;
    if (xml[close - 1] == '/') { // <color/>
      at = close;
      continue;
    }
    std::size_t text = close + 1, end = text;
    while (end < xml.size() && std::isspace(static_cast<unsigned char>(xml[end]))) ++end;
    if (end > text) {
      out.append(xml, copied, text - copied);
      copied = end;
      ++changed;
    }
    at = end;
  }
  if (changed == 0) return 0;
  out.append(xml, copied, std::string::npos);
  xml.swap(out);
  return changed;
}

} // namespace hemuro::physics
