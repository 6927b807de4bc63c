#include "geometry/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace hvisim {
namespace {

// Spreads the low 21 bits of v so that bit k lands on bit 3k.
std::uint64_t spread_bits(std::uint32_t v) {
  std::uint64_t x = v & 0x1fffffu;
  x = (x | x << 32) & 0x1f00000000ffffull;
  x = (x | x << 16) & 0x1f0000ff0000ffull;
  x = (x | x << 8) & 0x100f00f00f00f00full;
  x = (x | x << 4) & 0x10c30c30c30c30c3ull;
  x = (x | x << 2) & 0x1249249249249249ull;
  return x;
}

}  // namespace

std::uint64_t morton_code(std::uint32_t cx, std::uint32_t cy, std::uint32_t cz) {
  return spread_bits(cx) | spread_bits(cy) << 1 | spread_bits(cz) << 2;
}

std::vector<std::uint32_t> morton_order(const std::vector<Vec3>& points, double cell_m) {
  if (!(cell_m > 0)) throw std::invalid_argument("morton_order: the cell size must be positive");
  if (points.size() >= 0xffffffffull) throw std::length_error("morton_order: too many points");
  Vec3 lo{0, 0, 0};
  if (!points.empty()) lo = points.front();
  for (const Vec3& p : points) lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
  // Cells are floor(v / cell_m), the same boundaries as the neighbour grid's, counted
  // from the lowest occupied cell.
  const auto cell = [&](double v, double origin) {
    const double c = std::floor(v / cell_m) - std::floor(origin / cell_m);
    return static_cast<std::uint32_t>(std::clamp(c, 0.0, double{(1u << 21) - 1}));
  };
  std::vector<std::uint64_t> codes(points.size());
  for (std::size_t k = 0; k < points.size(); ++k)
    codes[k] = morton_code(cell(points[k].x, lo.x), cell(points[k].y, lo.y), cell(points[k].z, lo.z));
  std::vector<std::uint32_t> order(points.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return codes[a] < codes[b]; });
  return order;
}

}  // namespace hvisim
