#pragma once
// Minimum-cost assignment (Hungarian method, O(n^2 m)).

#include <cstddef>
#include <vector>

namespace hemuro::planning {

// cost is rows x cols with rows <= cols, row-major. Returns, for each row, the
// column assigned to it; every row gets a distinct column.
std::vector<std::size_t> min_cost_assignment(const std::vector<double>& cost, std::size_t rows, std::size_t cols);

} // namespace hemuro::planning
