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
// same distance, bit for bit), and half of its energy 1/2 k (r - r0)^2 goes to
// that particle's broken_energy_J. Returns the number of slots cleared.
// If `energies` is not null, per-particle energies are written there.
std::uint64_t compute_forces(ParticleState& state, BondSlots& bonds, const NeighborList& neighbors,
                             const InteractionTable& table, PotentialEnergies* energies);

}  // namespace hvisim
