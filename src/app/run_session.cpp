#include "app/run_session.hpp"

#include "app/instability_guard.hpp"
#include "app/interrupt.hpp"
#include "app/progress.hpp"

#include "core/fault_injection.hpp"
#include "dem/bond_pairs.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace hvisim {

io::SnapshotFrame snapshot_frame(const Simulation& sim, SnapshotScratch& scratch) {
  return snapshot_frame(sim.state(), sim.bonds(), sim.table(), sim.steps_done(), sim.time_s(), scratch);
}

io::SnapshotFrame snapshot_frame(const ParticleState& s, const BondSlots& bonds,
                                 const InteractionTable& table, std::int64_t step, double time_s,
                                 SnapshotScratch& scratch, bool rows_are_ids) {
  scratch.intact_bonds.resize(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) scratch.intact_bonds[i] = bonds.intact_count(i);
  intact_bond_pairs(bonds, scratch.bond_pairs, rows_are_ids ? s.id.data() : nullptr);
  io::SnapshotFrame f;
  f.time_s = time_s;
  f.step = step;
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
  f.intact_bonds = scratch.intact_bonds.data();
  f.bond_pairs = scratch.bond_pairs.data();
  f.bond_count = scratch.bond_pairs.size() / 2;
  f.material_mass_kg = table.mass_kg.data();
  f.material_count = table.mass_kg.size();
  return f;
}

io::EnergyRow energy_row(const EnergyAudit& a) {
  return {a.time_s,  a.kinetic_J,     a.pair_J,        a.bond_J,        a.broken_J,    a.plastic_J,
          a.total_J, a.px_kg_m_per_s, a.py_kg_m_per_s, a.pz_kg_m_per_s, a.bonds_intact};
}

void record_audit(RunStatistics& st, const EnergyAudit& a) {
  const auto& p0 = st.initial_momentum_kg_m_per_s;
  const double p0_norm = std::sqrt(p0[0] * p0[0] + p0[1] * p0[1] + p0[2] * p0[2]);
  const double dp = std::sqrt(std::pow(a.px_kg_m_per_s - p0[0], 2) + std::pow(a.py_kg_m_per_s - p0[1], 2) +
                              std::pow(a.pz_kg_m_per_s - p0[2], 2));
  st.max_energy_drift = std::max(st.max_energy_drift,
                                 std::abs(a.total_J - st.initial_energy_J) / std::abs(st.initial_energy_J));
  st.max_momentum_error = std::max(st.max_momentum_error, p0_norm > 0 ? dp / p0_norm : dp);
  st.min_pair_distance_m = std::min(st.min_pair_distance_m, a.min_pair_distance_m);
}

std::filesystem::path checkpoint_session(RunSession& session) {
  RunEngine& engine = *session.engine;
  // The same header on every rank (a shared file needs it): the slowest rank's wall time.
  const double wall_time_s = engine.agree_max(session.statistics.wall_time_s);
  const OutputPart part = engine.output_part();
  if (!part.state) return session.last_checkpoint;
  CheckpointHeader c;
  c.resolved_scenario_toml = session.resolved_scenario_toml;
  c.step = engine.steps_done();
  c.time_s = engine.time_s();
  c.broken_slots = engine.broken_slots();
  c.statistics = session.statistics;
  c.statistics.wall_time_s = wall_time_s;
  for (std::size_t k = 0; k < session.snapshots->frames_written(); ++k) {
    c.snapshot_times_s.push_back(session.snapshots->frame_time_s(k));
    c.snapshot_counts.push_back(session.snapshots->frame_count(k));
  }
  if (engine.writes()) session.energy_log->flush();  // energy.csv on disk reaches the checkpoint's time
  session.last_checkpoint = write_checkpoint(session.dir / "checkpoints", c, *part.state, *part.bonds, 2,
                                             part.sharing ? *part.sharing : io::FileSharing{}, part.rows);
  return session.last_checkpoint;
}

void write_snapshot_part(io::SnapshotSeries& series, const OutputPart& part, const InteractionTable& table,
                         std::int64_t step, double time_s, SnapshotScratch& scratch) {
  if (!part.state) return;
  io::SnapshotFrame frame =
      snapshot_frame(*part.state, *part.bonds, table, step, time_s, scratch, part.rows != nullptr);
  io::RowRuns bond_rows;
  if (part.rows) {
    bond_rows = part.bond_rows(frame.bond_count);
    frame.particle_rows = part.rows;
    frame.bond_rows = &bond_rows;
  }
  series.write(frame, part.sharing ? *part.sharing : io::FileSharing{});
}

void write_snapshot(RunSession& session, SnapshotScratch& scratch) {
  RunEngine& engine = *session.engine;
  write_snapshot_part(*session.snapshots, engine.output_part(), engine.table(), engine.steps_done(),
                      engine.time_s(), scratch);
}

namespace {

// Names the bodies that woke in the last step: those in `before` no longer sleeping.
void report_woken_bodies(const RunSession& session, const std::vector<int>& before) {
  const std::vector<int>& now = session.engine->sleeping_bodies();
  std::vector<std::string> woke;
  for (const int b : before)
    if (std::find(now.begin(), now.end(), b) == now.end())
      woke.push_back(session.body_names.at(static_cast<std::size_t>(b)));
  fmt::print(stderr, "\r{} woke at t = {:.4g} us: debris within reach\n", fmt::join(woke, ", "),
             session.engine->time_s() * 1e6);
}

}  // namespace

SessionResult run_session(RunSession& session) {
  RunEngine& sim = *session.engine;
  const bool writes = sim.writes();
  const RunPlan& plan = session.prepared.plan;
  const double max_drift = session.prepared.scenario.run.max_energy_drift;
  SnapshotScratch scratch;
  install_interrupt_handlers();

  Progress progress(plan.steps, plan.total_time_s, session.quiet || !writes);
  const auto wall_start = std::chrono::steady_clock::now();
  const double wall_before_s = session.statistics.wall_time_s;
  auto update_wall_time = [&] {
    session.statistics.wall_time_s =
        wall_before_s + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  auto every = [](std::int64_t step, std::int64_t n) { return n > 0 && step % n == 0; };
  std::vector<int> sleeping = sim.sleeping_bodies();
  std::size_t rebalances = sim.rebalances();

  for (std::int64_t step = sim.steps_done() + 1; step <= plan.steps; ++step) {
    const bool last = step == plan.steps;
    const bool checkpoint = !last && every(step, plan.checkpoint_every_steps);
    // Checkpoint steps are measured too, so that every checkpoint has passed the guard.
    const bool measure = last || checkpoint || every(step, plan.energy_every_steps);
    sim.step(measure);
    if (sim.sleeping_bodies().size() != sleeping.size()) {
      if (!session.quiet && writes) report_woken_bodies(session, sleeping);
      sleeping = sim.sleeping_bodies();
    }
    if (sim.rebalances() != rebalances) {
      rebalances = sim.rebalances();
      if (!session.quiet && writes)
        fmt::print(stderr, "\rdomains cut anew at t = {:.4g} us: the largest rank owned {:.2f} x the mean\n",
                   sim.time_s() * 1e6, sim.imbalance_seen());
    }
    if (measure) {
      const EnergyAudit audit = sim.audit();
      if (auto problem = sim.find_instability(audit, session.statistics.initial_energy_J, max_drift,
                                              session.body_names)) {
        update_wall_time();
        if (writes) session.energy_log->flush();
        return {SessionEnd::unstable, 0, *problem};
      }
      if (writes) session.energy_log->append(energy_row(audit));
      record_audit(session.statistics, audit);
    }
    if (last || every(step, plan.snapshot_every_steps)) write_snapshot(session, scratch);
    if (checkpoint) {
      update_wall_time();
      checkpoint_session(session);
    }
    if (fault_requested("interrupt", step)) std::raise(SIGINT);
    // Every rank stops at the same step, whichever of them the signal reached.
    if (const int signal = static_cast<int>(sim.agree_max(interrupt_signal())); signal != 0 && !last) {
      update_wall_time();
      checkpoint_session(session);
      return {SessionEnd::interrupted, signal, ""};
    }
    progress.update(step, sim.time_s());
  }
  update_wall_time();
  if (writes) session.energy_log->flush();
  progress.finish(sim.steps_done(), sim.time_s());
  return {SessionEnd::finished, 0, ""};
}

}  // namespace hvisim
