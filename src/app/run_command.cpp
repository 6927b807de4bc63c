// `hvisim run SCENARIO` and `hvisim run --resume RUN_DIR`: set up a run session
// (fresh, or from the newest readable checkpoint), run it, and report:
//   scenario.resolved.toml, energy.csv, snapshots/ (HDF5 + XDMF), checkpoints/, summary.json.
#include "app/analysis_output.hpp"
#include "app/commands.hpp"
#include "app/progress.hpp"
#include "app/run_report.hpp"
#include "app/run_session.hpp"
#include "io/atomic_file.hpp"
#include "io/output_dir.hpp"
#include "scenario/scenario_loader.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace hvisim {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> body_names_of(const BuiltSystem& system) {
  std::vector<std::string> names;
  for (const BodySummary& b : system.bodies) names.push_back(b.name);
  return names;
}

std::vector<std::string> material_names_of(const BuiltSystem& system) {
  std::vector<std::string> names;
  for (const ParticleModel& m : system.materials) names.push_back(m.material);
  return names;
}

int apply_threads(int requested, const Scenario& scenario) {
  const int threads = requested > 0 ? requested : scenario.run.threads;
  if (threads > 0) omp_set_num_threads(threads);
  return omp_get_max_threads();
}

// Bodies at rest that nothing has reached yet are not computed (simulation.hpp); the
// decision depends only on the state, so a resumed run makes the same one.
void put_untouched_bodies_to_sleep(RunSession& s) {
  if (!s.prepared.scenario.run.sleep_until_reached) return;
  const std::vector<int> sleeping = s.engine->let_untouched_bodies_sleep();
  if (s.quiet || !s.engine->writes() || sleeping.empty()) return;
  std::vector<std::string> names;
  for (const int b : sleeping) names.push_back(s.body_names.at(static_cast<std::size_t>(b)));
  fmt::print(stderr, "sleeping until reached: {} (run.sleep_until_reached)\n", fmt::join(names, ", "));
}

// A new run: resolved scenario, initial energy row, snapshot and checkpoint.
void start_fresh(RunSession& s, const fs::path& scenario_file, const parallel::Communicator& world) {
  PreparedRun& p = s.prepared;
  const bool writes = world.rank() == 0;
  if (writes) {
    const nlohmann::json description = describe_run(p.scenario, p.system, p.plan);
    io::write_file_atomically(s.dir / "scenario.resolved.toml",
                              s.resolved_scenario_toml + "\n" + describe_run_toml(description));
    if (!s.quiet)
      fmt::print(stderr, "hvisim run {} -> {}\n{}", scenario_file.string(), s.dir.string(),
                 describe_run_text(description));
  }
  s.engine = make_run_engine(world, std::move(p.system.state), std::move(p.system.bonds), p.system.table,
                             p.plan.dt_s, p.scenario.model.skin_fraction);
  put_untouched_bodies_to_sleep(s);
  // Every rank holds the series: with shared files they all write each snapshot.
  s.snapshots.emplace(s.dir / "snapshots", s.body_names, material_names_of(p.system));
  if (writes) s.energy_log.emplace(s.dir / "energy.csv");
  const EnergyAudit initial = s.engine->audit();
  s.statistics.initial_energy_J = initial.total_J;
  s.statistics.initial_momentum_kg_m_per_s = {initial.px_kg_m_per_s, initial.py_kg_m_per_s,
                                              initial.pz_kg_m_per_s};
  s.statistics.min_pair_distance_m = initial.min_pair_distance_m;
  if (writes) s.energy_log->append(energy_row(initial));
  SnapshotScratch scratch;
  write_snapshot(s, scratch);
  checkpoint_session(s);  // so that there is always a last good checkpoint
}

// The newest checkpoint in dir that reads back; a damaged newer one (a crash while
// writing it) is reported (by the writing rank) and skipped. Every rank of a
// distributed run reads the same files and so picks the same one.
Checkpoint newest_readable_checkpoint(const fs::path& dir, fs::path& used, bool report) {
  const auto files = list_checkpoints(dir / "checkpoints");
  if (files.empty())
    throw CheckpointError(fmt::format("no checkpoint in {}", (dir / "checkpoints").string()));
  for (const fs::path& file : files) {
    try {
      Checkpoint c = read_checkpoint(file);
      used = file;
      return c;
    } catch (const CheckpointError& e) {
      if (report) fmt::print(stderr, "warning: skipping {}\n", e.what());
    }
  }
  throw CheckpointError(fmt::format("no readable checkpoint in {}", (dir / "checkpoints").string()));
}

// A resumed run: everything from the checkpoint; the scenario is the one stored in it.
// The checkpoint holds the whole system, so it resumes on any number of ranks.
void resume(RunSession& s, const parallel::Communicator& world) {
  const bool writes = world.rank() == 0;
  fs::path file;
  Checkpoint c = newest_readable_checkpoint(s.dir, file, writes);
  s.prepared.scenario = load_scenario_string(c.resolved_scenario_toml, file.string(), {}, s.dir);
  s.prepared.scenario.output.dir = s.dir;
  s.prepared.system = build_system(s.prepared.scenario);
  s.prepared.plan = plan_run(s.prepared.scenario, s.prepared.system);
  if (c.state.size() != s.prepared.system.state.size())
    throw CheckpointError(fmt::format("{} holds {} particles but its scenario builds {}", file.string(),
                                      c.state.size(), s.prepared.system.state.size()));
  s.resolved_scenario_toml = c.resolved_scenario_toml;
  s.body_names = body_names_of(s.prepared.system);
  const PreparedRun& p = s.prepared;
  if (!s.quiet && writes)
    fmt::print(stderr, "hvisim run --resume {}: continuing from step {} of {} (t = {:.4g} us, {})\n",
               s.dir.string(), c.step, p.plan.steps, c.time_s * 1e6, file.filename().string());
  s.engine = make_run_engine(world, std::move(c.state), std::move(c.bonds), p.system.table, p.plan.dt_s,
                             p.scenario.model.skin_fraction, c.step, c.broken_slots);
  put_untouched_bodies_to_sleep(s);
  s.statistics = c.statistics;
  s.last_checkpoint = file;
  s.snapshots.emplace(s.dir / "snapshots", s.body_names, material_names_of(p.system));
  s.snapshots->resume_after(c.snapshot_times_s,
                            std::vector<std::size_t>(c.snapshot_counts.begin(), c.snapshot_counts.end()));
  if (!writes) return;
  s.energy_log.emplace(io::EnergyLog::continue_after(s.dir / "energy.csv", c.time_s));
}

// Collective (the final audit, the imbalance and the state checksum); the writing rank writes.
void write_summary(const RunSession& s, const RunOptions& options, int threads) {
  RunEngine& sim = *s.engine;
  const RunStatistics& st = s.statistics;
  const EnergyAudit final_audit = sim.audit();
  const double imbalance = sim.imbalance();
  const std::string checksum = sim.state_checksum();
  if (!sim.writes()) return;
  nlohmann::json summary;
  summary["hvisim_version"] = HVISIM_VERSION;
  summary["scenario"] = options.resume_dir ? (s.dir / "scenario.resolved.toml").string()
                                           : fs::absolute(options.scenario).string();
  summary["particles"] = sim.particles();
  summary["bonds_initial"] = s.prepared.system.bond_count;
  summary["bonds_broken"] = sim.bonds_broken();
  summary["steps"] = sim.steps_done();
  summary["dt_s"] = sim.dt_s();
  summary["simulated_time_s"] = sim.time_s();
  summary["contact_time_s"] = s.prepared.plan.contact_time_s;
  summary["wall_time_s"] = st.wall_time_s;
  summary["threads"] = threads;
  summary["ranks"] = sim.ranks();
  summary["load_imbalance"] = imbalance;  // largest owned count over the mean, at the end
  summary["rebalances"] = sim.rebalances();
  summary["particle_steps_per_second"] =
      static_cast<double>(sim.particles()) * static_cast<double>(sim.steps_done()) / st.wall_time_s;
  summary["energy_initial_J"] = st.initial_energy_J;
  summary["energy_final_J"] = final_audit.total_J;
  summary["energy_broken_bonds_J"] = final_audit.broken_J;
  summary["energy_plastic_heat_J"] = final_audit.plastic_J;
  summary["energy_max_relative_drift"] = st.max_energy_drift;
  summary["momentum_initial_kg_m_per_s"] = st.initial_momentum_kg_m_per_s;
  summary["momentum_relative_error"] = st.max_momentum_error;
  summary["min_pair_distance_over_r0"] = st.min_pair_distance_m / sim.table().r0_m;
  summary["closest_approach_estimate_over_r0"] =
      s.prepared.plan.automatic.closest_approach_m / sim.table().r0_m;
  summary["snapshots"] = s.snapshots->frames_written();
  summary["state_checksum"] = checksum;
  io::write_file_atomically(s.dir / "summary.json", summary.dump(2) + "\n");
  if (!options.quiet)
    fmt::print(stderr,
               "done: {} steps in {}, {:.3g} particle-steps/s, {} of {} bonds broken, energy drift {:.2e}, "
               "momentum error {:.2e}\n",
               sim.steps_done(), format_duration(st.wall_time_s),
               summary["particle_steps_per_second"].get<double>(), sim.bonds_broken(),
               s.prepared.system.bond_count, st.max_energy_drift, st.max_momentum_error);
  if (!options.quiet && sim.ranks() > 1)
    fmt::print(stderr,
               "      {} ranks, load imbalance {:.3f} at the end (largest owned count over the mean), {} "
               "rebalances\n",
               sim.ranks(), imbalance, sim.rebalances());
}

// The automatic time step assumed a closest approach; warn if the run went much stiffer (dt off by > sqrt 2).
void warn_if_stiffer_than_assumed(const RunSession& s) {
  const InteractionTable& table = s.engine->table();
  const RunPlan& plan = s.prepared.plan;
  double k_reached = 0;
  for (int a = 0; a < table.material_count; ++a)
    for (int b = 0; b < table.material_count; ++b)
      k_reached =
          std::max(k_reached, table.repulsion_curvature_N_per_m(a, b, s.statistics.min_pair_distance_m));
  if (!plan.dt_explicit && k_reached > 2 * plan.automatic.max_stiffness_N_per_m)
    fmt::print(
        stderr,
        "warning: particles came to {:.3f} r0 (estimate {:.3f} r0), where the pair stiffness is {:.2g} times "
        "what the automatic time step assumed; check convergence with a smaller model.dt_safety\n",
        s.statistics.min_pair_distance_m / table.r0_m, plan.automatic.closest_approach_m / table.r0_m,
        k_reached / plan.automatic.max_stiffness_N_per_m);
}

// The output folder is checked and made by the writing rank; the others learn from it
// whether to go on (before any collective of the engine).
void prepare_output_dir(const RunSession& s, const parallel::Communicator& world) {
  std::string problem;
  if (world.rank() == 0) {
    try {
      io::ensure_writable_output_dir(s.dir);
      fs::create_directories(s.dir / "snapshots");
    } catch (const io::OutputDirError& e) {
      problem = e.what();
    }
  }
  if (world.any(!problem.empty())) throw io::OutputDirError(problem);
}

int run(const RunOptions& options, const parallel::Communicator& world) {
  RunSession s;
  s.quiet = options.quiet;
  const bool writes = world.rank() == 0;
  if (options.resume_dir) {
    s.dir = fs::absolute(*options.resume_dir);
    resume(s, world);
  } else {
    s.prepared = prepare_run(options.scenario, options.overrides);
    s.dir = options.output_dir ? fs::absolute(*options.output_dir) : s.prepared.scenario.output.dir;
    s.resolved_scenario_toml = resolved_scenario_toml(s.prepared.scenario);
    s.body_names = body_names_of(s.prepared.system);
    prepare_output_dir(s, world);
  }
  const int threads = apply_threads(options.threads, s.prepared.scenario);
  if (!options.resume_dir) start_fresh(s, options.scenario, world);
  if (!s.quiet && writes) {
    if (world.size() > 1)
      fmt::print(stderr, "ranks {} x threads {}\n", world.size(), threads);
    else
      fmt::print(stderr, "threads {}\n", threads);
  }

  const SessionResult result = run_session(s);
  if (!writes && result.end != SessionEnd::finished)
    return result.end == SessionEnd::interrupted ? kExitInterruptedBase + result.signal : kExitRunFailed;
  switch (result.end) {
    case SessionEnd::interrupted:
      fmt::print(stderr,
                 "\ninterrupted by signal {} at step {} (t = {:.4g} us); checkpoint {}\nresume with: "
                 "hvisim run --resume {}\n",
                 result.signal, s.engine->steps_done(), s.engine->time_s() * 1e6, s.last_checkpoint.string(),
                 s.dir.string());
      return kExitInterruptedBase + result.signal;
    case SessionEnd::unstable:
      fmt::print(stderr, "\nerror: the run became unstable at {}\nlast good checkpoint: {}\n", result.message,
                 s.last_checkpoint.string());
      return kExitRunFailed;
    case SessionEnd::finished:
      break;
  }
  write_summary(s, options, threads);
  if (!writes) return kExitOk;
  try {
    RunAnalysisOptions analysis_options;
    analysis_options.quiet = options.quiet;
    analyze_run_directory(s.dir, analysis_options);
  } catch (const std::exception& e) {
    fmt::print(stderr, "warning: the analysis of the run failed: {}\n", e.what());
  }
  if (!s.quiet) warn_if_stiffer_than_assumed(s);
  return kExitOk;
}

}  // namespace

int run_command(const RunOptions& options) {
  // Bad input and an unusable folder or checkpoint are found by every rank alike (the
  // writing rank reports them); any other error may strike one rank alone, which then
  // ends them all rather than leave them waiting in a collective.
  const parallel::Communicator world = parallel::Communicator::world();
  const bool writes = world.rank() == 0;
  try {
    return run(options, world);
  } catch (const ScenarioError& e) {
    if (writes) fmt::print(stderr, "{}\n", e.what());
    return kExitBadInput;
  } catch (const CheckpointError& e) {
    if (writes) fmt::print(stderr, "error: cannot resume: {}\n", e.what());
    return kExitBadInput;
  } catch (const io::OutputDirError& e) {
    if (writes) fmt::print(stderr, "{}\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    if (world.size() > 1) {
      fmt::print(stderr, "\nerror: the run failed on rank {} of {}: {}\n", world.rank(), world.size(),
                 e.what());
      world.abort(kExitRunFailed);
    }
    fmt::print(stderr, "\nerror: the run failed: {}\n", e.what());
    return kExitRunFailed;
  }
}

}  // namespace hvisim
