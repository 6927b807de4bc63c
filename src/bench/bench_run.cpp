#include "bench/bench_run.hpp"

#include "core/process_memory.hpp"

#include <omp.h>
#include <chrono>
#include <cmath>

namespace hvisim {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double per_particle(double total, std::size_t n) { return n ? total / static_cast<double>(n) : 0.0; }

}  // namespace

BenchResult run_bench(const BenchOptions& o) {
  reset_peak_resident();
  const std::size_t resident_before = resident_bytes();

  BenchResult r;
  const Clock::time_point setup_start = Clock::now();
  BenchScene scene = make_bench_scene(o.scene, o.particles, o.bonds);
  r.scene = scene.name;
  r.description = scene.description;
  r.dt_s = scene.dt_s;
  Simulation sim(std::move(scene.particles.state), std::move(scene.particles.bonds), scene.table, scene.dt_s,
                 scene.skin_fraction);
  r.setup_s = seconds_since(setup_start);
  const std::size_t n = sim.state().size();
  r.particles = n;
  r.steps = o.steps;
  r.threads = omp_get_max_threads();
  const EnergyAudit start = sim.audit();
  r.bonds_per_particle_start = per_particle(2.0 * static_cast<double>(start.bonds_intact), n);
  const PhaseTimes setup_phases = sim.phase_times();

  const Clock::time_point stepping_start = Clock::now();
  for (std::int64_t step = 1; step <= o.steps; ++step) {
    sim.step(step == o.steps);
    if (o.progress && (step % 10 == 0 || step == o.steps)) o.progress(step, sim.time_s());
  }
  r.stepping_s = seconds_since(stepping_start);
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

}  // namespace hvisim
