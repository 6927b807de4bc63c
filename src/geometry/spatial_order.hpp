// Spatial ordering of particles for memory locality: sorting by the Morton
// (Z-order) code of their cell keeps particles that are close in space close in
// memory, so a force loop finds its partners' data in cache.
#pragma once

#include "geometry/vec3.hpp"

#include <cstdint>
#include <vector>

namespace hvisim {

// Morton code of a cell with non-negative integer coordinates below 2^21 each:
// the bits of x, y and z interleaved (x in the lowest position).
std::uint64_t morton_code(std::uint32_t cx, std::uint32_t cy, std::uint32_t cz);

// The order that sorts `points` by the Morton code of their cell floor(p / cell_m)
// (the cells of a grid through the origin, as the neighbour list's), ties kept in
// input order: order[k] is the index of the k-th point.
std::vector<std::uint32_t> morton_order(const std::vector<Vec3>& points, double cell_m);

}  // namespace hvisim
