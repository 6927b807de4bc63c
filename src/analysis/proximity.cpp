// unite_close_pairs: cell grid keyed by the packed integer cell triple (exact keys, no
// collisions within ±2^20 cells), then a 27-cell search per particle.
#include "analysis/proximity.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace hvisim::analysis {
namespace {

constexpr std::int64_t kOffset = 1 << 20;  // cell coordinates are stored as 21-bit unsigned fields

std::int64_t cell_of(double v, double inverse_cell) {
  return static_cast<std::int64_t>(std::floor(v * inverse_cell));
}

std::uint64_t key(std::int64_t i, std::int64_t j, std::int64_t k) {
  const auto field = [](std::int64_t c) { return static_cast<std::uint64_t>((c + kOffset) & 0x1fffff); };
  return field(i) | (field(j) << 21) | (field(k) << 42);
}

}  // namespace

void unite_close_pairs(std::size_t count, const double* x_m, const double* y_m, const double* z_m,
                       double distance_m, UnionFind& groups) {
  if (count == 0 || !(distance_m > 0.0)) return;
  const double inverse_cell = 1.0 / distance_m;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells;
  cells.reserve(count);
  for (std::size_t i = 0; i < count; ++i)
    cells[key(cell_of(x_m[i], inverse_cell), cell_of(y_m[i], inverse_cell), cell_of(z_m[i], inverse_cell))]
        .push_back(static_cast<std::uint32_t>(i));
  const double d2 = distance_m * distance_m;
  for (std::size_t i = 0; i < count; ++i) {
    const std::int64_t ci = cell_of(x_m[i], inverse_cell), cj = cell_of(y_m[i], inverse_cell),
                       ck = cell_of(z_m[i], inverse_cell);
    for (std::int64_t a = -1; a <= 1; ++a)
      for (std::int64_t b = -1; b <= 1; ++b)
        for (std::int64_t c = -1; c <= 1; ++c) {
          const auto found = cells.find(key(ci + a, cj + b, ck + c));
          if (found == cells.end()) continue;
          for (const std::uint32_t j : found->second) {
            if (j <= i) continue;
            const double dx = x_m[i] - x_m[j], dy = y_m[i] - y_m[j], dz = z_m[i] - z_m[j];
            if (dx * dx + dy * dy + dz * dz < d2) groups.unite(static_cast<std::uint32_t>(i), j);
          }
        }
  }
}

}  // namespace hvisim::analysis
