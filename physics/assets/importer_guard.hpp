#pragma once
// assimp 5.2.5's PLY and Collada importers hang, crash or abort on some
// malformed files (test/fuzz/crashes/). These checks read such a file first,
// completely and within bounds, so that assimp only ever sees a well-formed one;
// each throws LoadError naming the file, the line and what is wrong.

#include <cstddef>
#include <string>
#include <string_view>

namespace hemuro::physics {

// A PLY file (ASCII or binary): a header of known keywords in order, every
// element's instances present and numeric, list counts and face indices in range,
// coordinates finite.
void check_ply(const std::string& file, std::string_view bytes, std::size_t max_elements);

// A Collada document's numeric arrays (<p>, <vcount>, <v>, <h>, <int_array>,
// <float_array>) hold numbers only.
void check_collada_arrays(const std::string& file, std::string_view xml);

} // namespace hemuro::physics
