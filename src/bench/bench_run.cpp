#include "bench/bench_run.hpp"

#include "core/process_memory.hpp"
#include "parallel/distributed_simulation.hpp"

#include <omp.h>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace hvisim {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double per_particle(double total, std::size_t n) { return n ? total / static_cast<double>(n) : 0.0; }

// The scene of the options, with its name, description and time step noted in r.
BenchScene build_scene(const BenchOptions& o, BenchResult& r) {
  BenchScene scene = make_bench_scene(o.scene, o.particles, o.bonds);
  r.scene = scene.name;
  r.description = scene.description;
  r.dt_s = scene.dt_s;
  r.steps = o.steps;
  r.threads = omp_get_max_threads();
  return scene;
}

}  // namespace

BenchResult run_bench(const BenchOptions& o) {
  reset_peak_resident();
  const std::size_t resident_before = resident_bytes();

  BenchResult r;
  const Clock::time_point setup_start = Clock::now();
  BenchScene scene = build_scene(o, r);
  Simulation sim(std::move(scene.particles.state), std::move(scene.particles.bonds), scene.table, scene.dt_s,
                 scene.skin_fraction);
  r.setup_s = seconds_since(setup_start);
  const std::size_t n = sim.state().size();
  r.particles = n;
  const EnergyAudit start = sim.audit();
  r.bonds_per_particle_start = per_particle(2.0 * static_cast<double>(start.bonds_intact), n);
  const PhaseTimes setup_phases = sim.phase_times();

  r.round_trip_before = measure_core_round_trip();
  const Clock::time_point stepping_start = Clock::now();
  for (std::int64_t step = 1; step <= o.steps; ++step) {
    sim.step(step == o.steps);
    if (o.progress && (step % 10 == 0 || step == o.steps)) o.progress(step, sim.time_s());
  }
  r.stepping_s = seconds_since(stepping_start);
  r.round_trip_after = measure_core_round_trip();
  r.particle_steps_per_second =
      r.stepping_s > 0 ? static_cast<double>(n) * static_cast<double>(o.steps) / r.stepping_s : 0.0;
  const PhaseTimes& p = sim.phase_times();
  r.phases.integration_s = p.integration_s - setup_phases.integration_s;
  r.phases.neighbor_build_s = p.neighbor_build_s - setup_phases.neighbor_build_s;
  r.phases.bond_forces_s = p.bond_forces_s - setup_phases.bond_forces_s;
  r.phases.contact_forces_s = p.contact_forces_s - setup_phases.contact_forces_s;

  const EnergyAudit end = o.steps > 0 ? sim.audit() : start;
  r.bonds_per_particle_end = per_particle(2.0 * static_cast<double>(end.bonds_intact), n);
  r.energy_drift = start.total_J != 0 ? std::abs(end.total_J - start.total_J) / std::abs(start.total_J) : 0.0;
  r.bonds_broken = sim.bonds_broken();
  r.neighbor_builds = sim.neighbor_builds();
  r.contacts_per_particle = per_particle(static_cast<double>(sim.neighbors().index.size()), n);
  std::size_t partners = 0;
  for (std::uint32_t j : sim.bonds().partner) partners += j != kNoBond;
  r.slot_partners_per_particle = per_particle(static_cast<double>(partners), n);
  r.state_checksum = state_checksum(sim.state());
  r.engine_bytes_per_particle = per_particle(static_cast<double>(sim.memory_bytes()), n);

  if (o.write_output) {
    const Clock::time_point output_start = Clock::now();
    o.write_output(sim);
    r.output_s = seconds_since(output_start);
  }
  const std::size_t peak = peak_resident_bytes();
  r.bytes_per_particle =
      per_particle(peak > resident_before ? static_cast<double>(peak - resident_before) : 0.0, n);
  return r;
}

std::string distributed_refusal(const BenchOptions& o) {
  if (o.bonds == BenchBonds::unbreakable)
    return "unbreakable bonds run on one process only: a rank's halo must reach the longest bond, which has "
           "no bound then (use threads, -j)";
  return {};
}

BenchResult run_bench_distributed(const BenchOptions& o, const parallel::Communicator& comm) {
  if (const std::string refusal = distributed_refusal(o); !refusal.empty())
    throw std::invalid_argument(refusal);
  reset_peak_resident();
  const std::size_t resident_before = resident_bytes();

  BenchResult r;
  const Clock::time_point setup_start = Clock::now();
  BenchScene scene = build_scene(o, r);
  const std::size_t n = scene.particles.state.size();
  parallel::DistributedSimulation sim(comm, scene.particles.state, scene.particles.bonds, scene.table,
                                      scene.dt_s, scene.skin_fraction);
  scene = BenchScene{};  // every rank built the whole scene; keep only its part
  r.setup_s = comm.max(seconds_since(setup_start));
  r.particles = n;
  r.ranks = comm.size();
  const EnergyAudit start = sim.audit();
  r.bonds_per_particle_start = per_particle(2.0 * static_cast<double>(start.bonds_intact), n);
  const parallel::DistributedPhaseTimes before = sim.phase_times();

  const Clock::time_point stepping_start = Clock::now();
  for (std::int64_t step = 1; step <= o.steps; ++step) {
    sim.step(step == o.steps);
    if (o.progress && comm.rank() == 0 && (step % 10 == 0 || step == o.steps)) o.progress(step, sim.time_s());
  }
  r.stepping_s = comm.max(seconds_since(stepping_start));
  r.particle_steps_per_second =
      r.stepping_s > 0 ? static_cast<double>(n) * static_cast<double>(o.steps) / r.stepping_s : 0.0;
  const parallel::DistributedPhaseTimes& p = sim.phase_times();
  r.phases.integration_s = comm.max(p.integration_s - before.integration_s);
  r.phases.bond_forces_s = comm.max(p.forces_s - before.forces_s);  // the whole force pass
  r.communication_s =
      comm.max((p.ghost_refresh_s - before.ghost_refresh_s) + (p.redistribution_s - before.redistribution_s));
  r.reductions_s = comm.max(p.reductions_s - before.reductions_s);

  const EnergyAudit end = o.steps > 0 ? sim.audit() : start;
  r.bonds_per_particle_end = per_particle(2.0 * static_cast<double>(end.bonds_intact), n);
  r.energy_drift = start.total_J != 0 ? std::abs(end.total_J - start.total_J) / std::abs(start.total_J) : 0.0;
  r.bonds_broken = sim.bonds_broken();
  r.redistributions = sim.redistributions();
  r.rebalances = sim.rebalances();
  r.neighbor_builds = sim.redistributions() + 1;
  r.contacts_per_particle =
      per_particle(static_cast<double>(comm.sum(static_cast<std::uint64_t>(sim.contact_entries()))), n);
  r.imbalance = sim.imbalance();
  r.ghosts_per_owned =
      per_particle(static_cast<double>(comm.sum(static_cast<std::uint64_t>(sim.ghost_count()))), n);
  const std::size_t peak = peak_resident_bytes();
  r.bytes_per_particle =
      per_particle(comm.sum(peak > resident_before ? static_cast<double>(peak - resident_before) : 0.0), n);
  if (o.write_distributed_output) {
    const Clock::time_point output_start = Clock::now();
    o.write_distributed_output(sim);
    r.output_s = comm.max(seconds_since(output_start));
  }
  r.state_checksum = sim.state_checksum();
  return r;
}

}  // namespace hvisim
