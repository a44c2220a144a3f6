#pragma once
// The thesis's cost function (equation 2): lowest price wins an auction.

namespace hemuro::planning {

// price = alpha * energy [%] + (1 - alpha) * duration / relative deadline.
// alpha in [0, 1]; deadline > 0 [s].
inline double price(double energy, double duration, double deadline, double alpha) {
  return alpha * energy + (1.0 - alpha) * duration / deadline;
}

} // namespace hemuro::planning
