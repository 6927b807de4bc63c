// Verlet neighbour list for the repulsive contacts, built from a hashed cell grid.
//
// Every particle gets the full list (both i->j and j->i) of particles closer than
// the list radius r0 (1 + skin), sorted by storage index, so that each particle sums
// its forces in a fixed order. Cells are hashed into a table of ~2N buckets, so
// memory stays O(N) however far the debris cloud spreads. The list stays valid
// while no particle has moved more than skin/2 since the build.
#pragma once

#include "dem/particle_state.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hvisim {

struct NeighborList {
  std::vector<std::uint64_t> offset;  // size N + 1; neighbours of i: index[offset[i] .. offset[i+1])
  std::vector<std::uint32_t> index;
  double radius_m = 0;
  std::size_t builds = 0;

  std::size_t count(std::size_t i) const { return offset[i + 1] - offset[i]; }
};

class NeighborListBuilder {
 public:
  // Rebuilds `list` for the current positions with the given radius.
  void build(const ParticleState& state, double radius_m, NeighborList& list);

  // True once some particle has moved more than half the skin since the last build.
  bool needs_rebuild(const ParticleState& state, double skin_m) const;

  // Positions at the last build, for the displacement check.
  const std::vector<double>& reference_x() const { return ref_x_; }

 private:
  std::vector<double> ref_x_, ref_y_, ref_z_;
  std::vector<std::int64_t> cell_x_, cell_y_, cell_z_;
  std::vector<std::uint32_t> bucket_of_;
  std::vector<std::uint32_t> bucket_start_;
  std::vector<std::uint32_t> sorted_;
  std::vector<std::uint32_t> fill_;  // next free slot per bucket during the counting sort
  std::vector<std::uint64_t> counts_;
};

// O(N^2) reference: pairs closer than radius, same layout and order. Tests use it as the oracle.
NeighborList brute_force_neighbor_list(const ParticleState& state, double radius_m);

}  // namespace hvisim
