// A small impact run twice: by the single-process engine and by the distributed one
// (on the ranks of the given communicator), for the tests to compare bit for bit.
#pragma once

#include "dem/simulation.hpp"
#include "dem/system_builder.hpp"
#include "dem/time_step.hpp"
#include "parallel/distributed_simulation.hpp"

#include "../support/test_scenarios.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace hvisim::testing {

struct ComparedRuns {
  std::string serial_checksum, distributed_checksum;  // the distributed one on rank 0 only
  std::string streamed_checksum;                      // DistributedSimulation::state_checksum, rank 0
  std::uint64_t serial_broken = 0, distributed_broken = 0;
  EnergyAudit serial_audit, distributed_audit;
  std::size_t redistributions = 0;
  std::size_t rebalances = 0;
  std::size_t ghosts = 0;  // on this rank at the end
  double imbalance = 1;
  std::vector<int> serial_sleeping, distributed_sleeping;      // bodies asleep at the start
  std::int64_t serial_woke_at = -1, distributed_woke_at = -1;  // step after which none sleeps (-1: never)
};

// A 1.6 mm sphere into a 0.4 mm plate at 4 km/s (r0 = 0.2 mm, about 2,600 particles):
// bonds break and particles cross domain boundaries within `steps`.
inline Scenario small_impact(BondModel bond) {
  Scenario s = sphere_on_plate(1.6e-3, 0.4e-3, 4e-3, 4000, 0.2e-3, 0);
  s.model.bond = bond;
  return s;
}

// Runs `steps` steps, or to the scenario's end time if steps = 0; with `sleep`, both
// engines first let untouched bodies sleep.
inline ComparedRuns run_both(
    const Scenario& scenario, int steps, parallel::Communicator comm, bool sleep = false,
    double rebalance_threshold = parallel::DistributedSimulation::kDefaultRebalanceThreshold) {
  BuiltSystem sys = build_system(scenario);
  const TimeStepChoice dt = choose_time_step(sys.table, scenario.projectile.speed_m_per_s,
                                             scenario.model.dt_safety, scenario.model.max_step_fraction);
  ComparedRuns out;
  parallel::DistributedSimulation distributed(comm, sys.state, sys.bonds, sys.table, dt.dt_s,
                                              scenario.model.skin_fraction);
  distributed.set_rebalance_threshold(rebalance_threshold);
  Simulation serial(std::move(sys.state), std::move(sys.bonds), sys.table, dt.dt_s,
                    scenario.model.skin_fraction);
  if (sleep) {
    out.serial_sleeping = serial.let_untouched_bodies_sleep();
    out.distributed_sleeping = distributed.let_untouched_bodies_sleep();
  }
  if (steps == 0) steps = static_cast<int>(std::ceil(scenario.run.end_time_s / dt.dt_s));
  for (int step = 1; step <= steps; ++step) {
    const bool measure = step == steps;
    const bool serial_slept = !serial.sleeping_bodies().empty();
    const bool distributed_slept = !distributed.sleeping_bodies().empty();
    serial.step(measure);
    distributed.step(measure);
    if (serial_slept && serial.sleeping_bodies().empty()) out.serial_woke_at = step;
    if (distributed_slept && distributed.sleeping_bodies().empty()) out.distributed_woke_at = step;
  }
  out.serial_checksum = state_checksum(serial.state());
  out.serial_broken = serial.bonds_broken();
  out.serial_audit = serial.audit();
  out.distributed_audit = distributed.audit();
  out.distributed_broken = distributed.bonds_broken();
  out.redistributions = distributed.redistributions();
  out.rebalances = distributed.rebalances();
  out.ghosts = distributed.ghost_count();
  out.imbalance = distributed.imbalance();
  const parallel::AssembledSystem whole = distributed.gather();
  if (comm.rank() == 0) out.distributed_checksum = state_checksum(whole.state);
  out.streamed_checksum = distributed.state_checksum();
  return out;
}

}  // namespace hvisim::testing
