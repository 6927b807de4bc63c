// The engine of a run, seen from the run session: the single-process Simulation, or
// the distributed engine on the ranks of an MPI run (parallel/distributed_simulation.hpp).
// One time loop (run_session.cpp) drives both. Calls marked collective are made by
// every rank in the same order; on a single process they are plain calls.
//
// Output: app/output_part.hpp.
#pragma once

#include "app/instability_guard.hpp"
#include "app/output_part.hpp"
#include "dem/simulation.hpp"
#include "parallel/communicator.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hvisim {

// The whole system on the writing process; both null on the other ranks.
struct WholeSystem {
  const ParticleState* state = nullptr;
  const BondSlots* bonds = nullptr;
};

class RunEngine {
 public:
  virtual ~RunEngine() = default;

  // This process writes the run's files and its progress (rank 0; a single process always).
  virtual bool writes() const = 0;
  virtual int ranks() const = 0;

  virtual void step(bool measure) = 0;                        // collective
  virtual EnergyAudit audit() const = 0;                      // collective
  virtual std::vector<int> let_untouched_bodies_sleep() = 0;  // collective
  virtual const std::vector<int>& sleeping_bodies() const = 0;
  virtual std::int64_t steps_done() const = 0;
  virtual double time_s() const = 0;
  virtual double dt_s() const = 0;
  virtual std::uint64_t broken_slots() const = 0;
  std::uint64_t bonds_broken() const { return broken_slots() / 2; }
  virtual std::size_t particles() const = 0;  // of the whole system
  virtual const InteractionTable& table() const = 0;

  // Collective. The whole system, in id order, on the writing process; valid until
  // the next call of step() or whole().
  virtual WholeSystem whole() = 0;

  // Collective. state_checksum of the whole system on the writing process (empty elsewhere).
  virtual std::string state_checksum() = 0;

  // Collective. What this process writes of the particle files; valid until the next
  // call of step(), whole() or output_part().
  virtual OutputPart output_part() = 0;

  // Collective. The instability guard over the whole system after a measured step;
  // the same answer on every rank.
  virtual std::optional<std::string> find_instability(const EnergyAudit& audit, double initial_energy_J,
                                                      double max_energy_drift,
                                                      const std::vector<std::string>& body_names) = 0;

  // Collective. The largest of the ranks' values (a signal that reached any rank, a wall time).
  virtual double agree_max(double value) const = 0;

  // Collective. Largest owned count over the mean (1 on a single process).
  virtual double imbalance() const = 0;
  // Times the domains were cut anew for balance (0 on a single process), and the
  // imbalance that the last redistribution found before any re-cut (the same on every rank).
  virtual std::size_t rebalances() const = 0;
  virtual double imbalance_seen() const = 0;

  // Ends every rank after an error on this one (a single process just returns).
  virtual void abort_others(int exit_code) const = 0;
};

// A single process when `comm` has one rank, else the distributed engine; `steps_done`
// and `broken_slots` continue a checkpoint (0 for a fresh run).
std::unique_ptr<RunEngine> make_run_engine(const parallel::Communicator& comm, ParticleState state,
                                           BondSlots bonds, const InteractionTable& table, double dt_s,
                                           double skin_fraction, std::int64_t steps_done = 0,
                                           std::uint64_t broken_slots = 0);

}  // namespace hvisim
