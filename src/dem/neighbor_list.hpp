// Verlet neighbour list for the repulsive contacts, built from a hashed cell grid.
//
// Every particle gets the full list (both i->j and j->i) of particles closer than
// the list radius r0 (1 + skin), sorted by storage index, so that each particle sums
// its forces in a fixed order. Partners held in a particle's bond slots are left
// out when the slots are given: the force pass evaluates those pairs from the
// slots (bond_slots.hpp), so an intact solid has an almost empty contact list.
//
// Cells are hashed into a table of about N/2 buckets, so memory stays O(N) however
// far the debris cloud spreads. The list stays valid while no two particles have
// moved closer by more than the skin since the build; the caller keeps that bound
// (verlet_drift.hpp, simulation.hpp).
#pragma once

#include "dem/bond_slots.hpp"
#include "dem/particle_state.hpp"
#include "dem/thread_ranges.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hvisim {

struct NeighborList {
  std::vector<std::uint32_t> offset;  // size N + 1; neighbours of i: index[offset[i] .. offset[i+1])
  std::vector<std::uint32_t> index;
  double radius_m = 0;
  std::size_t builds = 0;

  std::size_t count(std::size_t i) const { return offset[i + 1] - offset[i]; }
  std::size_t bytes() const { return (offset.capacity() + index.capacity()) * sizeof(std::uint32_t); }
};

// Three arrays of at least N doubles that a build may overwrite: its copy of the
// positions in the grid's bucket order. The engine lends the force arrays, which no
// build reads and the next force pass overwrites; without them the builder keeps
// arrays of its own (24 bytes per particle).
struct NeighborBuildScratch {
  double *x = nullptr, *y = nullptr, *z = nullptr;
};

class NeighborListBuilder {
 public:
  // Rebuilds `list` for the current positions with the given radius, leaving out
  // each particle's bond-slot partners when `slot_partners` is given. Particles
  // flagged in `skip` get an empty list (sleeping bodies: nothing is within reach).
  // The threads take `ranges` when given (for these particles, skipping the same ones),
  // otherwise ranges balanced by the build's own time per chunk at the build before
  // (ranges of equal awake particles at the first); the list is the same either way.
  void build(const ParticleState& state, double radius_m, NeighborList& list,
             const BondSlots* slot_partners = nullptr, const std::uint8_t* skip = nullptr,
             const ThreadRanges* ranges = nullptr, NeighborBuildScratch scratch = {});

  // Sorts the particles into the hashed grid for `radius_m` without building a list;
  // then for_each_within() visits the pairs. Used to find the initial bonds.
  void prepare_grid(const ParticleState& state, double radius_m);

  // Calls visit(j) for every particle j != i closer than the grid radius to i, in
  // an unspecified order. Safe to call from many threads at once.
  template <class Visit>
  void for_each_within(const ParticleState& s, std::size_t i, Visit&& visit) const;

  // Drops the chunk times of the last build, so that the next build's ranges count
  // awake particles (call when the split of the work changed, e.g. a body woke).
  void forget_thread_times() { balance_.forget(); }

  // Heap bytes held between builds.
  std::size_t bytes() const;

 private:
  static constexpr int kCellBits = 21;  // per axis; cells wrap (a far cell only adds candidates)
  static constexpr std::uint64_t kCellMask = (1ull << kCellBits) - 1;

  static std::uint64_t pack(std::int64_t cx, std::int64_t cy, std::int64_t cz) {
    return (static_cast<std::uint64_t>(cx) & kCellMask) |
           (static_cast<std::uint64_t>(cy) & kCellMask) << kCellBits |
           (static_cast<std::uint64_t>(cz) & kCellMask) << (2 * kCellBits);
  }
  // A cell's bucket: a hash of its row (cy, cz) plus cx, so that the cells cx - 1,
  // cx, cx + 1 of one row usually lie in three consecutive buckets, which a build
  // reads as one range (gather_candidates).
  std::uint32_t bucket(std::uint64_t key) const {
    const std::uint64_t row = (key >> kCellBits) * 0x9E3779B97F4A7C15ull;
    return static_cast<std::uint32_t>(((row >> bucket_shift_) + (key & kCellMask)) & bucket_mask_);
  }
  std::int64_t cell_of(double x) const { return static_cast<std::int64_t>(std::floor(x * inv_cell_)); }

  // The particles of the 27 cells around one cell, with their positions copied
  // contiguously (one per thread; reused for the next particle of the same cell).
  struct Candidates {
    std::uint64_t cell = 0;
    bool valid = false;
    std::size_t count = 0;
    std::vector<std::uint32_t> index;
    std::vector<double> x, y, z;
    std::vector<std::uint64_t> within_bits;  // scratch of append_within: bit k, candidate k is within reach
    std::vector<std::uint32_t> kept;         // scratch of append_within
    void resize(std::size_t n) {
      kept.resize(n);
      index.resize(n);
      x.resize(n);
      y.resize(n);
      z.resize(n);
    }
  };
  // Fills `near` with the particles of the 27 cells around particle i's cell, from the
  // positions in bucket order (sorted.x[k] is the position of particle sorted_[k]).
  void gather_candidates(const ParticleState& s, std::size_t i, const NeighborBuildScratch& sorted,
                         Candidates& near) const;
  // Appends to `out` the candidates closer than the radius to i, except i and its slot partners.
  void append_within(const ParticleState& s, std::size_t i, Candidates& near, const BondSlots* slot_partners,
                     std::vector<std::uint32_t>& out) const;

  double cell_m_ = 0, inv_cell_ = 0;
  int bucket_shift_ = 64;
  std::uint64_t bucket_mask_ = 0;                        // buckets - 1 (a power of two, at least 4)
  std::vector<std::uint64_t> cell_key_;                  // packed cell of each particle at the last grid
  std::vector<std::uint32_t> bucket_start_;              // size buckets + 1
  std::vector<std::uint32_t> sorted_;                    // particles ordered by bucket, by index within one
  std::vector<std::vector<std::uint32_t>> chunk_lists_;  // per build chunk, reused between builds
  std::vector<std::uint32_t> chunk_list_start_;          // where each chunk's lists start in the list
  std::vector<double> own_scratch_x_, own_scratch_y_, own_scratch_z_;  // when build() is lent none
  ThreadBalance balance_;  // the build's thread ranges when it is given none
};

template <class Visit>
void NeighborListBuilder::for_each_within(const ParticleState& s, std::size_t i, Visit&& visit) const {
  const double xi = s.x_m[i], yi = s.y_m[i], zi = s.z_m[i];
  const std::int64_t cx = cell_of(xi), cy = cell_of(yi), cz = cell_of(zi);
  const double r2max = cell_m_ * cell_m_;
  for (std::int64_t dz = -1; dz <= 1; ++dz)
    for (std::int64_t dy = -1; dy <= 1; ++dy)
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        const std::uint64_t key = pack(cx + dx, cy + dy, cz + dz);
        const std::uint32_t b = bucket(key);
        for (std::uint32_t k = bucket_start_[b]; k < bucket_start_[b + 1]; ++k) {
          const std::uint32_t j = sorted_[k];
          // Hash collisions put other cells in the bucket: keep only the cell asked for.
          if (j == i || cell_key_[j] != key) continue;
          const double ddx = xi - s.x_m[j], ddy = yi - s.y_m[j], ddz = zi - s.z_m[j];
          if (ddx * ddx + ddy * ddy + ddz * ddz < r2max) visit(j);
        }
      }
}

// O(N^2) reference: pairs closer than radius, same layout and order. Tests use it as the oracle.
NeighborList brute_force_neighbor_list(const ParticleState& state, double radius_m,
                                       const BondSlots* slot_partners = nullptr);

}  // namespace hvisim
