// The particle model on many ranks (MPI), with the same results bit for bit as one
// process (dem/simulation.hpp). Each rank owns the particles inside its domain
// (domain_decomposition.hpp) and holds ghosts: read-only copies of the other ranks'
// particles within the halo width of its domain.
//
// Why the bits agree. Each particle sums its own forces, in an order fixed by ids
// alone: its bond slots in slot order (ordered by the partner's id at t = 0), then
// its neighbour-list contacts by storage index, and a rank stores its owned and
// ghost particles together in id order, as a single process stores all of them. The
// ghosts' positions and velocities are exact copies, so every pair distance, force
// and bond failure is computed from the same bits. The decisions that need the
// whole system are exact reductions: the velocity box and the largest speed relative
// to its centre (maxima) decide the neighbour rebuilds on every rank at the same step,
// and a bond that breaks is cleared by each of its two particles' owners from the
// same distance.
//
// The step, on every rank:
//   1. opening half kick and drift of the owned particles (dem/verlet_drift.hpp);
//   2. displacement bound += dt max|v - w| (max over all ranks; w, the reference
//      velocity, is the centre of the last step's velocity box: dem/verlet_drift.hpp);
//      past skin/2:
//        redistribute: particles that left the domain move to their new owner with
//        their bonds (as partner ids) and bond state, the ghosts are chosen anew
//        and the neighbour list is rebuilt;
//      otherwise: the ghosts' positions and velocities are refreshed from their owners;
//   3. deviatoric bonds only: the mean stretch of each owned particle's bonds
//      (dem/forces.hpp: mean_bond_stretch), sent to the ranks that hold it as a
//      ghost, whose bonds are not stored there (a second exchange per step);
//   4. the force pass over the owned particles, bond failures, closing half kick.
//
// Halo width [ours]: a ghost set chosen at a rebuild must serve until the next one,
// while no two particles move apart or together by more than the skin. The owned
// particles' partners then lie within the list radius r0 + skin (contacts), within
// r_fail + skin (intact bonds: at most r_fail apart at the last pass, then at most
// skin closer or farther) or farther than r0 + skin (broken bonds, which then cannot
// touch before the next rebuild: their slot is left empty on this rank). So
//   halo = max(r0 + skin, r_fail + skin)   over the materials' failure lengths.
//
// The energy audit is a sum over ranks whose last bits depend on the rank count (the
// state's do not). Each rank builds the whole initial system and keeps its domain
// (docs/ARCHITECTURE.md, Distributed runs, says what is still O(N) per rank).
#pragma once

#include "dem/bond_slots.hpp"
#include "dem/forces.hpp"
#include "dem/interactions.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/particle_state.hpp"
#include "dem/simulation.hpp"
#include "parallel/communicator.hpp"
#include "parallel/domain_decomposition.hpp"
#include "parallel/id_index.hpp"
#include "parallel/particle_record.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace hvisim::parallel {

// Wall-clock seconds of this rank in each part of the step, since construction.
struct DistributedPhaseTimes {
  double integration_s = 0;     // kick and drift of the owned particles
  double ghost_refresh_s = 0;   // sending and receiving the ghosts' motion between rebuilds
  double redistribution_s = 0;  // migration, new ghosts, local layout, neighbour list
  double forces_s = 0;          // the force pass with failures and the closing kick (deviatoric
                                // bonds: with the mean-stretch pass and its exchange)
  double reductions_s = 0;      // waiting in the global max and sums (includes load imbalance)
};

class DistributedSimulation {
 public:
  // Collective. Every rank passes the same whole initial system (built the same way
  // on each rank, e.g. by build_system) and keeps the particles of its own domain.
  // A resumed run passes the checkpoint's step count and cleared slots (as Simulation's
  // resuming constructor).
  DistributedSimulation(Communicator comm, const ParticleState& whole, const BondSlots& whole_bonds,
                        InteractionTable table, double dt_s, double skin_fraction,
                        std::int64_t steps_done = 0, std::uint64_t broken_slots = 0);

  // Collective. Sleeping bodies, decided and woken exactly as Simulation does
  // (simulation.hpp), from global reductions: a body sleeps if all its particles, on
  // every rank, are at rest at their lattice sites and no other body's particle is
  // within the wake distance of its bounding box.
  std::vector<int> let_untouched_bodies_sleep();
  const std::vector<int>& sleeping_bodies() const { return sleeping_bodies_; }
  double wake_distance_m() const { return table_.list_cutoff_m + skin_m_; }

  // Collective. One velocity-Verlet step (as Simulation::step).
  void step(bool measure);

  // Collective. Energies and momentum of the whole system after the last measured
  // step, the same on every rank.
  EnergyAudit audit() const;

  // Collective. The whole system on rank 0, in id order (empty on the other ranks).
  AssembledSystem gather() const;

  // Collective. state_checksum (simulation.hpp) of the whole system, on rank 0 (empty
  // elsewhere). The owned particles stream to rank 0 in id order, a block of ids at a
  // time: rank 0 holds one block (at most 2^18 particles), never the whole system.
  std::string state_checksum() const;

  // This rank's owned particles in id order, the bond partners as ids (assemble_part):
  // its share of a shared output file. Needs ids_are_rows().
  AssembledSystem owned_part() const;
  // True if the initial system's ids were its storage indices 0..N-1 (build_system's
  // numbering): then a particle's id is its row in the output files.
  bool ids_are_rows() const { return ids_are_rows_; }

  // Collective. The particle (by id) with the closest neighbour in the last measured
  // step and that distance, over all ranks (distance infinity and id 0 if none).
  std::pair<std::uint64_t, double> closest_pair() const;

  // Collective. True if any owned particle on any rank has a non-finite position or velocity.
  bool any_non_finite() const;

  // Collective. Largest owned count over the mean: 1 is a perfect balance.
  double imbalance() const;

  std::size_t owned_count() const { return owned_; }
  std::size_t ghost_count() const { return local_.size() - owned_; }
  const std::vector<DomainBox>& domains() const { return boxes_; }
  double halo_m() const { return halo_m_; }
  const InteractionTable& table() const { return table_; }
  double dt_s() const { return dt_s_; }
  std::int64_t steps_done() const { return steps_; }
  double time_s() const { return static_cast<double>(steps_) * dt_s_; }
  std::uint64_t broken_slots() const { return broken_slots_; }
  std::uint64_t bonds_broken() const { return broken_slots_ / 2; }
  std::size_t redistributions() const { return redistributions_; }

  // Load balance [ours]: at a redistribution, if the largest rank owns more than
  // `threshold` times the mean (default kDefaultRebalanceThreshold), the domains are
  // cut anew by bisection of the current positions before the particles move to their
  // owners. The state's bits do not depend on the domains, only the speed does.
  static constexpr double kDefaultRebalanceThreshold = 1.2;
  void set_rebalance_threshold(double threshold) { rebalance_threshold_ = threshold; }
  std::size_t rebalances() const { return rebalances_; }
  // Largest over mean owned count at the last redistribution, before any rebalance.
  double imbalance_seen() const { return imbalance_seen_; }
  const Communicator& communicator() const { return comm_; }
  const DistributedPhaseTimes& phase_times() const { return phase_times_; }
  // This rank's neighbour-list entries (owned particles' contacts) and bond-slot partners.
  std::size_t contact_entries() const { return neighbors_.index.size(); }

 private:
  void owned_records(std::vector<ParticleRecord>& records) const;
  // Lays out this rank's particles from its owned records: ghosts, id order, bond
  // partners as local indices, the neighbour list.
  void lay_out(std::vector<ParticleRecord>& owned);
  void redistribute();
  void rebalance();  // collective: new domains from the current positions
  void refresh_ghosts();
  // Collective. Sends value(i) of each owned particle i that another rank holds as a
  // ghost to that rank, where store(ghost index, value) receives it.
  template <class T, class Value, class Store>
  void send_to_ghosts(Value value, Store store);
  // Collective. compute_forces over this rank's particles, with the ghosts' mean bond
  // stretch from their owners for deviatoric bonds.
  ForcePassStats force_pass(double half_dt_s, bool measure);
  BondStateKinds bond_state_kinds() const { return {table_.any_ductile(), table_.any_cavitation_damage()}; }
  bool wake_reached_bodies();  // collective; true if a body woke
  void flag_skipped();         // skip_ from ghost_ and the sleeping bodies
  NeighborBuildScratch force_scratch() {
    return {local_.fx_N.data(), local_.fy_N.data(), local_.fz_N.data()};
  }

  Communicator comm_;
  InteractionTable table_;
  std::vector<DomainBox> boxes_;           // index = rank
  ParticleState local_;                    // owned and ghost particles together, in id order
  BondSlots bonds_;                        // local indices; ghosts have no slots
  std::vector<std::uint64_t> partner_id_;  // kMaxBondsPerParticle per local particle (ghosts: none)
  std::vector<std::uint8_t> ghost_;        // 1: a copy of another rank's particle
  std::vector<std::uint8_t> skip_;         // 1: a ghost or asleep (not drifted, listed or evaluated)
  std::vector<int> sleeping_bodies_;
  std::vector<DomainBox> sleeping_boxes_;  // bounding box of each sleeping body
  std::size_t owned_ = 0;
  std::vector<std::vector<std::uint32_t>> ghosts_sent_;      // per rank: local indices sent as ghosts
  std::vector<std::vector<std::uint32_t>> ghosts_received_;  // per rank: local indices of its ghosts here
  NeighborList neighbors_;
  NeighborListBuilder builder_;
  PotentialEnergies energies_;
  std::vector<double> inverse_mass_;  // per material, 1/kg
  double dt_s_;
  double skin_m_;
  double halo_m_;
  RebuildTrigger rebuild_trigger_;  // advanced by the speeds of all ranks
  double measured_time_s_ = 0;
  std::int64_t steps_ = 0;
  std::uint64_t broken_slots_ = 0;
  std::size_t redistributions_ = 0;
  std::size_t rebalances_ = 0;
  double rebalance_threshold_ = kDefaultRebalanceThreshold;
  double imbalance_seen_ = 1;
  bool ids_are_rows_ = false;
  DistributedPhaseTimes phase_times_;
  IdIndex index_of_id_;                                   // local particles' ids -> local indices
  std::vector<ParticleRecord> records_, record_scratch_;  // redistribution buffers, kept between calls
};

}  // namespace hvisim::parallel
