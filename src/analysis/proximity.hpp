// Proximity grouping: joins every pair of particles closer than a given distance, found with
// a hashed cell grid (cells of that size; only the 27 cells around a particle are searched).
// Used to count fragments the way experiments do: touching pieces count as one.
#pragma once

#include <cstddef>

#include "analysis/union_find.hpp"

namespace hvisim::analysis {

// Unites i and j in `groups` for every pair with |x_i - x_j| < distance_m.
void unite_close_pairs(std::size_t count, const double* x_m, const double* y_m, const double* z_m,
                       double distance_m, UnionFind& groups);

}  // namespace hvisim::analysis
