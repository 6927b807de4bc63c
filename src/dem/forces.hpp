// The force pass: LJ repulsion over the neighbour list, Hooke tension over the
// bonds, bond failure. Each particle sums its own forces in a fixed order
// (neighbours by index, then bonds by slot), so the result does not depend on
// the thread count.
#pragma once

#include "dem/bond_slots.hpp"
#include "dem/interactions.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/particle_state.hpp"

#include <cstdint>
#include <vector>

namespace hvisim {

// Per-particle potential energies of the last force pass that asked for them
// (each pair's energy is split half-half between its two particles).
struct PotentialEnergies {
  std::vector<double> pair_J;
  std::vector<double> bond_J;
  std::vector<double> min_pair_distance_m;  // closest neighbour of each particle, for the time-step check
};

// Computes forces at the current positions into state.f*. A bond whose length
// exceeds its failure length is cleared from the slot of the particle being
// evaluated (its partner clears its own slot in the same pass: both see the
// same distance, bit for bit).
//
// Energy of a broken bond [ours]: the bond breaks at some instant within the
// step, and removing its force k (r - r0) for the whole second half kick would
// err by about F v dt / 2 per break if only its stored energy 1/2 k (r - r0)^2
// were tallied. So each particle tallies, in broken_energy_J, half the stored
// energy plus the kinetic energy the broken bonds' force would have given it in
// the half kick that follows (half_dt_s; velocities are then v(t - dt/2)):
//   dK_i = 1/2 m |v_i + h (f_i + F_b) / m|^2 - 1/2 m |v_i + h f_i / m|^2,  h = dt / 2,
// with f_i the force without the broken bonds and F_b theirs. The audited total
// then equals the velocity-Verlet energy with the bond kept for this step: the
// break costs no O(dt) drift. Pass half_dt_s = 0 when no half kick follows.
// Returns the number of slots cleared. If `energies` is not null, per-particle
// energies are written there.
std::uint64_t compute_forces(ParticleState& state, BondSlots& bonds, const NeighborList& neighbors,
                             const InteractionTable& table, double half_dt_s, PotentialEnergies* energies);

}  // namespace hvisim
