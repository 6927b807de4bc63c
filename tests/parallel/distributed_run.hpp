// A small impact run twice: by the single-process engine and by the distributed one
// (on the ranks of the given communicator), for the tests to compare bit for bit.
#pragma once

#include "dem/simulation.hpp"
#include "dem/system_builder.hpp"
#include "dem/time_step.hpp"
#include "parallel/distributed_simulation.hpp"

#include "../support/test_scenarios.hpp"

#include <string>

namespace hvisim::testing {

struct ComparedRuns {
  std::string serial_checksum, distributed_checksum;  // the distributed one on rank 0 only
  std::uint64_t serial_broken = 0, distributed_broken = 0;
  EnergyAudit serial_audit, distributed_audit;
  std::size_t redistributions = 0;
  std::size_t ghosts = 0;  // on this rank at the end
  double imbalance = 1;
};

// A 1.6 mm sphere into a 0.4 mm plate at 4 km/s (r0 = 0.2 mm, about 2,600 particles):
// bonds break and particles cross domain boundaries within `steps`.
inline Scenario small_impact(BondModel bond) {
  Scenario s = sphere_on_plate(1.6e-3, 0.4e-3, 4e-3, 4000, 0.2e-3, 0);
  s.model.bond = bond;
  return s;
}

inline ComparedRuns run_both(const Scenario& scenario, int steps, parallel::Communicator comm) {
  BuiltSystem sys = build_system(scenario);
  const TimeStepChoice dt = choose_time_step(sys.table, scenario.projectile.speed_m_per_s,
                                             scenario.model.dt_safety, scenario.model.max_step_fraction);
  ComparedRuns out;
  parallel::DistributedSimulation distributed(comm, sys.state, sys.bonds, sys.table, dt.dt_s,
                                              scenario.model.skin_fraction);
  Simulation serial(std::move(sys.state), std::move(sys.bonds), sys.table, dt.dt_s,
                    scenario.model.skin_fraction);
  for (int step = 1; step <= steps; ++step) {
    const bool measure = step == steps;
    serial.step(measure);
    distributed.step(measure);
  }
  out.serial_checksum = state_checksum(serial.state());
  out.serial_broken = serial.bonds_broken();
  out.serial_audit = serial.audit();
  out.distributed_audit = distributed.audit();
  out.distributed_broken = distributed.bonds_broken();
  out.redistributions = distributed.redistributions();
  out.ghosts = distributed.ghost_count();
  out.imbalance = distributed.imbalance();
  const parallel::AssembledSystem whole = distributed.gather();
  if (comm.rank() == 0) out.distributed_checksum = state_checksum(whole.state);
  return out;
}

}  // namespace hvisim::testing
