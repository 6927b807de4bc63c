// `hvisim run`: simulate a scenario and write its outputs:
//   scenario.resolved.toml, energy.csv, snapshots/ (HDF5 + XDMF), summary.json.
#include "app/commands.hpp"
#include "app/prepared_run.hpp"
#include "app/progress.hpp"
#include "app/run_report.hpp"
#include "dem/simulation.hpp"
#include "io/atomic_file.hpp"
#include "io/energy_log.hpp"
#include "io/snapshot_writer.hpp"
#include "scenario/scenario_loader.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

namespace hvisim {
namespace {

io::SnapshotFrame frame_of(const Simulation& sim, std::vector<std::int32_t>& intact_scratch) {
  const ParticleState& s = sim.state();
  intact_scratch.resize(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) intact_scratch[i] = sim.bonds().intact_count(i);
  io::SnapshotFrame f;
  f.time_s = sim.time_s();
  f.step = sim.steps_done();
  f.count = s.size();
  f.id = s.id.data();
  f.x_m = s.x_m.data();
  f.y_m = s.y_m.data();
  f.z_m = s.z_m.data();
  f.vx_m_per_s = s.vx_m_per_s.data();
  f.vy_m_per_s = s.vy_m_per_s.data();
  f.vz_m_per_s = s.vz_m_per_s.data();
  f.x0_m = s.x0_m.data();
  f.y0_m = s.y0_m.data();
  f.z0_m = s.z0_m.data();
  f.body = s.body.data();
  f.material = s.material.data();
  f.intact_bonds = intact_scratch.data();
  return f;
}

io::EnergyRow row_of(const EnergyAudit& a) {
  return {a.time_s,  a.kinetic_J,     a.pair_J,        a.bond_J,        a.broken_J,
          a.total_J, a.px_kg_m_per_s, a.py_kg_m_per_s, a.pz_kg_m_per_s, a.bonds_intact};
}

double momentum_norm(const EnergyAudit& a) {
  return std::sqrt(a.px_kg_m_per_s * a.px_kg_m_per_s + a.py_kg_m_per_s * a.py_kg_m_per_s +
                   a.pz_kg_m_per_s * a.pz_kg_m_per_s);
}

double momentum_difference(const EnergyAudit& a, const EnergyAudit& b) {
  const double dx = a.px_kg_m_per_s - b.px_kg_m_per_s, dy = a.py_kg_m_per_s - b.py_kg_m_per_s,
               dz = a.pz_kg_m_per_s - b.pz_kg_m_per_s;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

int simulate(PreparedRun& p, const RunOptions& options) {
  namespace fs = std::filesystem;
  const fs::path dir = options.output_dir ? *options.output_dir : p.scenario.output.dir;
  fs::create_directories(dir / "snapshots");

  const int threads = options.threads > 0 ? options.threads : p.scenario.run.threads;
  if (threads > 0) omp_set_num_threads(threads);
  const int threads_used = omp_get_max_threads();

  const nlohmann::json description = describe_run(p.scenario, p.system, p.plan);
  io::write_file_atomically(dir / "scenario.resolved.toml",
                            resolved_scenario_toml(p.scenario) + "\n" + describe_run_toml(description));
  if (!options.quiet)
    fmt::print(stderr, "hvisim run {} -> {}\n{}threads {}\n", options.scenario.string(), dir.string(),
               describe_run_text(description), threads_used);

  std::vector<std::string> body_names, material_names;
  for (const BodySummary& b : p.system.bodies) body_names.push_back(b.name);
  for (const ParticleModel& m : p.system.materials) material_names.push_back(m.material);

  Simulation sim(std::move(p.system.state), std::move(p.system.bonds), p.system.table, p.plan.dt_s,
                 p.scenario.model.skin_fraction);
  io::SnapshotSeries snapshots(dir / "snapshots", body_names, material_names);
  io::EnergyLog energy_log(dir / "energy.csv");
  std::vector<std::int32_t> intact_scratch;

  const EnergyAudit initial = sim.audit();
  energy_log.append(row_of(initial));
  snapshots.write(frame_of(sim, intact_scratch));
  double max_drift = 0.0, max_momentum_error = 0.0, min_pair_distance_m = initial.min_pair_distance_m;
  const double p0 = momentum_norm(initial);

  Progress progress(p.plan.steps, p.plan.total_time_s, options.quiet);
  const auto wall_start = std::chrono::steady_clock::now();
  for (std::int64_t step = 1; step <= p.plan.steps; ++step) {
    const bool last = step == p.plan.steps;
    const bool measure = last || step % p.plan.energy_every_steps == 0;
    sim.step(measure);
    if (measure) {
      const EnergyAudit a = sim.audit();
      if (!std::isfinite(a.total_J)) {
        fmt::print(stderr, "\nerror: non-finite energy at step {} (t = {:.4g} us): time step too large?\n",
                   step, sim.time_s() * 1e6);
        return kExitRunFailed;
      }
      energy_log.append(row_of(a));
      max_drift = std::max(max_drift, std::abs(a.total_J - initial.total_J) / std::abs(initial.total_J));
      max_momentum_error = std::max(max_momentum_error, momentum_difference(a, initial) / p0);
      min_pair_distance_m = std::min(min_pair_distance_m, a.min_pair_distance_m);
    }
    if (last || step % p.plan.snapshot_every_steps == 0) snapshots.write(frame_of(sim, intact_scratch));
    progress.update(step, sim.time_s());
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  progress.finish(sim.steps_done(), sim.time_s());

  const EnergyAudit final_audit = sim.audit();
  nlohmann::json summary;
  summary["hvisim_version"] = HVISIM_VERSION;
  summary["scenario"] = fs::absolute(options.scenario).string();
  summary["particles"] = sim.state().size();
  summary["bonds_initial"] = p.system.bond_count;
  summary["bonds_broken"] = sim.bonds_broken();
  summary["steps"] = sim.steps_done();
  summary["dt_s"] = sim.dt_s();
  summary["simulated_time_s"] = sim.time_s();
  summary["contact_time_s"] = p.plan.contact_time_s;
  summary["wall_time_s"] = wall_s;
  summary["threads"] = threads_used;
  summary["particle_steps_per_second"] =
      static_cast<double>(sim.state().size()) * static_cast<double>(sim.steps_done()) / wall_s;
  summary["neighbor_list_builds"] = sim.neighbor_builds();
  summary["energy_initial_J"] = initial.total_J;
  summary["energy_final_J"] = final_audit.total_J;
  summary["energy_broken_bonds_J"] = final_audit.broken_J;
  summary["energy_max_relative_drift"] = max_drift;
  summary["momentum_initial_kg_m_per_s"] = {initial.px_kg_m_per_s, initial.py_kg_m_per_s,
                                            initial.pz_kg_m_per_s};
  summary["momentum_relative_error"] = max_momentum_error;
  summary["min_pair_distance_over_r0"] = min_pair_distance_m / sim.table().r0_m;
  summary["closest_approach_estimate_over_r0"] = p.plan.automatic.closest_approach_m / sim.table().r0_m;
  summary["snapshots"] = snapshots.frames_written();
  summary["state_checksum"] = state_checksum(sim.state());
  io::write_file_atomically(dir / "summary.json", summary.dump(2) + "\n");

  if (!options.quiet)
    fmt::print(stderr,
               "done: {} steps in {}, {:.3g} particle-steps/s, {} of {} bonds broken, energy drift {:.2e}, "
               "momentum error {:.2e}\n",
               sim.steps_done(), format_duration(wall_s), summary["particle_steps_per_second"].get<double>(),
               sim.bonds_broken(), p.system.bond_count, max_drift, max_momentum_error);
  // The automatic time step assumed a closest approach; warn if the run went much stiffer (dt off by > sqrt
  // 2).
  const InteractionTable& table = sim.table();
  const double eps_max = *std::max_element(table.epsilon_J.begin(), table.epsilon_J.end());
  const double k_reached = lj_curvature_N_per_m(min_pair_distance_m, eps_max, table.sigma_m);
  if (!p.plan.dt_explicit && k_reached > 2 * p.plan.automatic.max_stiffness_N_per_m && !options.quiet)
    fmt::print(
        stderr,
        "warning: particles came to {:.3f} r0 (estimate {:.3f} r0), where the pair stiffness is {:.2g} times "
        "what the automatic time step assumed; check convergence with a smaller model.dt_safety\n",
        min_pair_distance_m / table.r0_m, p.plan.automatic.closest_approach_m / table.r0_m,
        k_reached / p.plan.automatic.max_stiffness_N_per_m);
  return kExitOk;
}

}  // namespace

int run_command(const RunOptions& options) {
  PreparedRun p;
  try {
    p = prepare_run(options.scenario, options.overrides);
  } catch (const ScenarioError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return kExitBadInput;
  }
  try {
    return simulate(p, options);
  } catch (const std::exception& e) {
    fmt::print(stderr, "\nerror: the run failed: {}\n", e.what());
    return kExitRunFailed;
  }
}

}  // namespace hvisim
