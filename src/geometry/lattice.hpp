// Close-packed lattices of points with nearest-neighbour distance r0.
//
// FCC: the points h (i, j, l) with i + j + l even, h = r0 / sqrt(2); the [001]
// axis is z, so (001) layers are h apart. HCP: triangular layers (in-plane
// spacing r0) stacked ABAB along z, layer spacing r0 sqrt(2/3).
// Both fill space with r0^3 / sqrt(2) per point.
#pragma once

#include "geometry/vec3.hpp"
#include "scenario/scenario.hpp"

#include <functional>
#include <vector>

namespace hvisim {

// Spacing between successive lattice layers along z.
double lattice_layer_spacing_m(LatticeType lattice, double r0_m);

// All lattice points p with lo <= p <= hi (component-wise, with a tolerance of
// 1e-9 r0), for a lattice that has a point at `anchor`, in a fixed order
// (z layer, then y, then x).
std::vector<Vec3> lattice_points_in_box(LatticeType lattice, double r0_m, Vec3 anchor, Vec3 lo, Vec3 hi);

// Lattice points inside the box that also satisfy `inside`.
std::vector<Vec3> lattice_points_where(LatticeType lattice, double r0_m, Vec3 anchor, Vec3 lo, Vec3 hi,
                                       const std::function<bool(Vec3)>& inside);

}  // namespace hvisim
