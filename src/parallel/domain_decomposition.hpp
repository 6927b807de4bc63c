// Spatial domain decomposition by recursive coordinate bisection (RCB) on particle
// counts: the set of particles is cut by a plane across its longest extent so that
// each side holds particles in proportion to the ranks it gets, and each side again,
// until there is one domain per rank. The domains tile all of space: the outer faces
// lie at infinity, so a particle that flies off anywhere still has an owner.
#pragma once

#include "dem/particle_state.hpp"

#include <vector>

namespace hvisim::parallel {

// Half-open box [lo, hi) per axis, in metres; faces may be +-infinity.
struct DomainBox {
  double lo[3];
  double hi[3];
  bool contains(double x, double y, double z) const {
    return lo[0] <= x && x < hi[0] && lo[1] <= y && y < hi[1] && lo[2] <= z && z < hi[2];
  }
  // Squared distance from a point to the box (0 inside), m^2.
  double distance_squared(double x, double y, double z) const;
};

// One box per rank (index = rank) for the particles' current positions. Depends only
// on the positions (ties on a coordinate are broken by id), so every rank computes
// the same boxes from the same state.
std::vector<DomainBox> bisect_domains(const ParticleState& state, int ranks);

// The ranks other than `rank` whose boxes come closer than `distance_m` to its box
// (ascending): the only ranks that can need ghosts of its particles within that
// distance, or send it theirs.
std::vector<int> ranks_within(const std::vector<DomainBox>& boxes, int rank, double distance_m);

// The rank whose box holds the point; throws if none does (a NaN position).
int owner_of(const std::vector<DomainBox>& boxes, double x, double y, double z);

}  // namespace hvisim::parallel
