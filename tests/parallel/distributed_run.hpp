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
  // The bond state gathered on rank 0 against the single process's (true elsewhere):
  // intact masks, plastic elongations, heat and cavitation damage, bit for bit.
  bool same_bond_state = true;
  std::size_t plastic_slots = 0, damaged_slots = 0;  // single process: slots with p != 0, damage > 0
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

// The same with the deviatoric bond and a cavitation time of 10 ns [a test's choice]:
// bonds flow longer and shorter, gather damage, and break. On the derived lattice, whose
// stiffer bonds reach the cavitation strain within the tests' few hundred steps.
inline Scenario deviatoric_small_impact() {
  Scenario s = small_impact(BondModel::deviatoric);
  s.model.parameters = ParameterSource::derived;
  s.model.cavitation_time_s = 10e-9;
  return s;
}

// The audits' energies of two engines agree to round-off, not bit for bit: the state is
// the same, but after a redistribution the distributed engine holds its particles in
// another order, and the sums over them round differently (measured: the kinetic energy
// of the calibrated 6061-T6 impact 1.4e-14 J apart, 3e-16 of it).
inline constexpr double kAuditRelativeTolerance = 1e-13;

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
  if (comm.rank() == 0) {
    out.distributed_checksum = state_checksum(whole.state);
    const BondSlots& a = serial.bonds();
    const BondSlots& b = whole.bonds;
    out.same_bond_state = a.intact_mask == b.intact_mask && a.plastic_m == b.plastic_m &&
                          a.plastic_heat_J == b.plastic_heat_J &&
                          a.cavitation_damage_s == b.cavitation_damage_s;
    for (double p : a.plastic_m) out.plastic_slots += p != 0 ? 1 : 0;
    for (double d : a.cavitation_damage_s) out.damaged_slots += d > 0 ? 1 : 0;
  }
  out.streamed_checksum = distributed.state_checksum();
  return out;
}

}  // namespace hvisim::testing
