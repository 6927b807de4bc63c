#include "dem/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hvisim {
namespace {

std::uint32_t hash_cell(std::int64_t cx, std::int64_t cy, std::int64_t cz, std::uint32_t mask) {
  // Large odd multipliers spread neighbouring cells over the table.
  const auto h = static_cast<std::uint64_t>(cx) * 0x9E3779B185EBCA87ull ^
                 static_cast<std::uint64_t>(cy) * 0xC2B2AE3D27D4EB4Full ^
                 static_cast<std::uint64_t>(cz) * 0x165667B19E3779F9ull;
  return static_cast<std::uint32_t>((h ^ (h >> 29)) & mask);
}

}  // namespace

void NeighborListBuilder::build(const ParticleState& s, double radius_m, NeighborList& list) {
  const std::size_t n = s.size();
  if (n >= 0xffffffffull) throw std::length_error("too many particles for 32-bit neighbour indices");
  list.radius_m = radius_m;
  ++list.builds;
  ref_x_ = s.x_m;
  ref_y_ = s.y_m;
  ref_z_ = s.z_m;

  std::uint32_t table = 1;
  while (table < 2 * n) table <<= 1;
  const std::uint32_t mask = table - 1;
  const double inv_cell = 1.0 / radius_m;

  cell_x_.resize(n);
  cell_y_.resize(n);
  cell_z_.resize(n);
  bucket_of_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    cell_x_[i] = static_cast<std::int64_t>(std::floor(s.x_m[i] * inv_cell));
    cell_y_[i] = static_cast<std::int64_t>(std::floor(s.y_m[i] * inv_cell));
    cell_z_[i] = static_cast<std::int64_t>(std::floor(s.z_m[i] * inv_cell));
    bucket_of_[i] = hash_cell(cell_x_[i], cell_y_[i], cell_z_[i], mask);
  }

  // Counting sort of particles by bucket (stable: by index within a bucket).
  bucket_start_.assign(static_cast<std::size_t>(table) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++bucket_start_[bucket_of_[i] + 1];
  for (std::uint32_t b = 0; b < table; ++b) bucket_start_[b + 1] += bucket_start_[b];
  sorted_.resize(n);
  fill_.assign(bucket_start_.begin(), bucket_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) sorted_[fill_[bucket_of_[i]]++] = static_cast<std::uint32_t>(i);

  const double r2max = radius_m * radius_m;
  // Visits every particle j != i in the 27 cells around i that is closer than the radius.
  auto for_each_neighbor = [&](std::size_t i, auto&& visit) {
    const double xi = s.x_m[i], yi = s.y_m[i], zi = s.z_m[i];
    for (std::int64_t dz = -1; dz <= 1; ++dz)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const std::int64_t cx = cell_x_[i] + dx, cy = cell_y_[i] + dy, cz = cell_z_[i] + dz;
          const std::uint32_t b = hash_cell(cx, cy, cz, mask);
          for (std::uint32_t k = bucket_start_[b]; k < bucket_start_[b + 1]; ++k) {
            const std::uint32_t j = sorted_[k];
            // Hash collisions put other cells in the bucket: keep only the cell asked for.
            if (j == i || cell_x_[j] != cx || cell_y_[j] != cy || cell_z_[j] != cz) continue;
            const double ddx = xi - s.x_m[j], ddy = yi - s.y_m[j], ddz = zi - s.z_m[j];
            if (ddx * ddx + ddy * ddy + ddz * ddz < r2max) visit(j);
          }
        }
  };

  counts_.assign(n + 1, 0);
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t c = 0;
    for_each_neighbor(i, [&](std::uint32_t) { ++c; });
    counts_[i + 1] = c;
  }
  list.offset.resize(n + 1);
  list.offset[0] = 0;
  for (std::size_t i = 0; i < n; ++i) list.offset[i + 1] = list.offset[i] + counts_[i + 1];
  list.index.resize(list.offset[n]);
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t* out = list.index.data() + list.offset[i];
    std::size_t c = 0;
    for_each_neighbor(i, [&](std::uint32_t j) { out[c++] = j; });
    std::sort(out, out + c);
  }
}

bool NeighborListBuilder::needs_rebuild(const ParticleState& s, double skin_m) const {
  const std::size_t n = s.size();
  if (ref_x_.size() != n) return true;
  const double limit2 = 0.25 * skin_m * skin_m;
  bool moved = false;
#pragma omp parallel for schedule(static) reduction(|| : moved)
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = s.x_m[i] - ref_x_[i], dy = s.y_m[i] - ref_y_[i], dz = s.z_m[i] - ref_z_[i];
    moved = moved || (dx * dx + dy * dy + dz * dz > limit2);
  }
  return moved;
}

NeighborList brute_force_neighbor_list(const ParticleState& s, double radius_m) {
  const std::size_t n = s.size();
  NeighborList list;
  list.radius_m = radius_m;
  list.offset.assign(n + 1, 0);
  const double r2max = radius_m * radius_m;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const double dx = s.x_m[i] - s.x_m[j], dy = s.y_m[i] - s.y_m[j], dz = s.z_m[i] - s.z_m[j];
      if (dx * dx + dy * dy + dz * dz < r2max) list.index.push_back(static_cast<std::uint32_t>(j));
    }
    list.offset[i + 1] = list.index.size();
  }
  return list;
}

}  // namespace hvisim
