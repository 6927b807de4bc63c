// The time loop of the particle model: velocity Verlet with a Verlet-skin
// neighbour list, no damping, no thermostat, and the energy audit
//   E = kinetic + pair + intact bonds + broken bonds (running sum)
//       + plastic heat of ductile and deviatoric bonds (running sum) = const.
#pragma once

#include "dem/bond_slots.hpp"
#include "dem/forces.hpp"
#include "dem/interactions.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/particle_state.hpp"
#include "dem/verlet_drift.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace hvisim {

// Wall-clock seconds spent in each phase of the step, since construction.
struct PhaseTimes {
  double integration_s = 0;     // kicks, drift, the displacement check
  double neighbor_build_s = 0;  // neighbour list rebuilds
  double bond_forces_s = 0;     // bond-slot partners: bonds, their failure and their repulsion
  double contact_forces_s = 0;  // other repulsive contacts (neighbour list)
};

struct EnergyAudit {
  double time_s = 0;
  double kinetic_J = 0;
  double pair_J = 0;
  double bond_J = 0;
  double broken_J = 0;
  double plastic_J = 0;  // heat dissipated by the plastic flow of ductile bonds
  double total_J = 0;
  double px_kg_m_per_s = 0, py_kg_m_per_s = 0, pz_kg_m_per_s = 0;
  std::int64_t bonds_intact = 0;
  double min_pair_distance_m = 0;  // closest pair at this instant
};

class Simulation {
 public:
  // Takes ownership of the initial state; computes the initial forces and energies.
  Simulation(ParticleState state, BondSlots bonds, InteractionTable table, double dt_s, double skin_fraction);

  // Continues from a checkpointed state that has already done `steps_done` steps and
  // cleared `broken_slots` bond slots. Forces are recomputed: they depend only on the
  // positions and intact bonds, so the continuation is bit for bit the same.
  Simulation(ParticleState state, BondSlots bonds, InteractionTable table, double dt_s, double skin_fraction,
             std::int64_t steps_done, std::uint64_t broken_slots);

  // Advances one step: v += dt/2 f/m; x += dt v; forces; v += dt/2 f/m.
  // With measure = true the force pass also records the potential energies, so
  // that audit() describes the state after this step.
  void step(bool measure);

  // Sleeping bodies [ours]: a body whose every particle sits at its initial lattice
  // position with zero velocity is in equilibrium (each bond at its rest length, each
  // contact at r0: the forces are round-off, about 1e-19 of k r0), and stays so until
  // another particle comes within reach. Such a body sleeps: it is not drifted, kicked,
  // listed or force-evaluated until an awake particle comes within
  //   wake distance = list radius + skin = r0 + 2 skin
  // of its bounding box (checked every step after the drift; a particle moves far less
  // than the skin per step). It then wakes for good and the neighbour list is rebuilt.
  // Run time is saved on Whipple rear walls while the debris crosses the gap. Whether a
  // body sleeps depends only on the state, so a resumed run sleeps the same bodies.
  // Call once after construction, before the first step; returns the sleeping bodies.
  std::vector<int> let_untouched_bodies_sleep();
  const std::vector<int>& sleeping_bodies() const { return sleeping_bodies_; }
  double wake_distance_m() const { return table_.list_cutoff_m + skin_m_; }

  // Multiplies the velocities of the particles of `body` (every particle if body < 0)
  // by `factor` (0 < factor <= 1): viscous damping for quasi-static virtual
  // experiments only (calibration/). It removes energy, so the audit's total is
  // then no longer conserved. Impact runs never call it.
  void damp_velocities(double factor, int body = -1);

  // Energies and momentum after the last measured step (or the initial state).
  EnergyAudit audit() const;

  const ParticleState& state() const { return state_; }
  const BondSlots& bonds() const { return bonds_; }
  const InteractionTable& table() const { return table_; }
  const NeighborList& neighbors() const { return neighbors_; }
  double dt_s() const { return dt_s_; }
  double time_s() const { return time_s_; }
  std::int64_t steps_done() const { return steps_; }
  std::uint64_t bonds_broken() const { return broken_slots_ / 2; }
  std::uint64_t broken_slots() const { return broken_slots_; }

  // The particle with the closest neighbour in the last measured step, and that distance.
  std::pair<std::size_t, double> closest_pair() const;
  std::size_t neighbor_builds() const { return neighbors_.builds; }
  const PhaseTimes& phase_times() const { return phase_times_; }

  // Heap bytes held by the engine: particle state, bond slots, neighbour list and
  // its builder, per-chunk energies.
  std::size_t memory_bytes() const;

 private:
  void rebuild_neighbors();
  void run_force_pass(double half_dt_s, bool measure);
  bool wake_reached_bodies();  // true if a body woke

  struct Box {
    double lo[3], hi[3];
  };

  ParticleState state_;
  BondSlots bonds_;
  InteractionTable table_;
  NeighborList neighbors_;
  NeighborListBuilder builder_;
  ThreadBalance balance_;  // the threads' ranges for the drift and the force pass, cut at each build
  PotentialEnergies energies_;
  PhaseTimes phase_times_;
  std::vector<double> inverse_mass_;  // per material, 1/kg
  std::vector<std::uint8_t> asleep_;  // per particle; empty when no body sleeps
  std::vector<int> sleeping_bodies_;
  std::vector<Box> sleeping_boxes_;  // bounding box of each sleeping body
  double dt_s_;
  double skin_m_;
  RebuildTrigger rebuild_trigger_;
  double time_s_ = 0;
  double measured_time_s_ = 0;
  std::int64_t steps_ = 0;
  std::uint64_t broken_slots_ = 0;
};

// Kinetic energy sum_i 1/2 m_i |v_i|^2 over the particles not flagged in `skip`
// (ghosts of a distributed run), summed in fixed blocks (deterministic_sum). Both
// engines call this one body, so equal states give equal bits.
double kinetic_energy_J(const ParticleState& state, const std::vector<double>& mass_kg_by_material,
                        const std::uint8_t* skip = nullptr);

// FNV-1a (64 bit) over the bytes of x, y, z, vx, vy, vz of every particle in id
// order, as 16 hex digits: equal checksums mean bit-identical final states.
std::string state_checksum(const ParticleState& state);

}  // namespace hvisim
