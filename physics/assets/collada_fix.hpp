#pragma once
// assimp 5.1/5.2 cannot parse a Collada <color> whose text starts with
// whitespace (assimp issues #4951, #5591), which common exporters write. The
// text is normalised in memory before assimp reads it.

#include <string>

namespace hemuro::physics {

// Removes leading whitespace from the text of every <color> element; returns
// how many were changed.
std::size_t strip_collada_color_whitespace(std::string& xml);

} // namespace hemuro::physics
