// Squared distance from a point to an axis-aligned box, shared by the sleeping-body
// checks of both engines and the domains of the distributed one: the same bits
// wherever it is computed.
#pragma once

#include <algorithm>

namespace hvisim {

// 0 inside the box [lo, hi]; faces may lie at +-infinity. Units of the inputs, squared.
inline double box_distance_squared(const double lo[3], const double hi[3], double x, double y, double z) {
  const double p[3] = {x, y, z};
  double d2 = 0;
  for (int a = 0; a < 3; ++a) {
    const double d = std::max({lo[a] - p[a], 0.0, p[a] - hi[a]});
    d2 += d * d;
  }
  return d2;
}

}  // namespace hvisim
