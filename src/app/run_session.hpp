// One session of a run: the time loop from a start step to the end, with energy
// rows, snapshots, checkpoints, the instability guard and clean stops on SIGINT/
// SIGTERM. A fresh run and a resumed one differ only in how the session is set up
// (run_command.cpp); from there on both follow the same code, so a resumed run
// ends bit for bit where the uninterrupted one would.
#pragma once

#include "app/prepared_run.hpp"
#include "app/run_engine.hpp"
#include "checkpoint/checkpoint.hpp"
#include "dem/simulation.hpp"
#include "io/energy_log.hpp"
#include "io/snapshot_writer.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hvisim {

struct RunSession {
  std::filesystem::path dir;
  PreparedRun prepared;                // scenario, plan and the built system (its state is moved into sim)
  std::string resolved_scenario_toml;  // as stored in checkpoints
  std::vector<std::string> body_names;
  // Set up by run_command.cpp (fresh or resumed); always present while the session runs.
  // In a distributed run every rank has one; only the writing rank (engine->writes())
  // has the snapshot series and the energy log.
  std::unique_ptr<RunEngine> engine;
  RunStatistics statistics;
  std::optional<io::SnapshotSeries> snapshots;
  std::optional<io::EnergyLog> energy_log;
  std::filesystem::path last_checkpoint;
  bool quiet = false;
};

enum class SessionEnd { finished, interrupted, unstable };

struct SessionResult {
  SessionEnd end = SessionEnd::finished;
  int signal = 0;       // for interrupted
  std::string message;  // for unstable
};

// Steps from the simulation's current step to the plan's last one.
SessionResult run_session(RunSession& session);

// Collective. Writes a checkpoint of the session's current state (on the writing
// rank); returns its path.
std::filesystem::path checkpoint_session(RunSession& session);

// Updates the running statistics from an audit.
void record_audit(RunStatistics& statistics, const EnergyAudit& audit);

io::EnergyRow energy_row(const EnergyAudit& audit);
// A snapshot of the simulation's state; the scratch vectors hold per-particle bond
// counts and the intact bond pairs, and must outlive the frame.
struct SnapshotScratch {
  std::vector<std::int32_t> intact_bonds;
  std::vector<std::uint32_t> bond_pairs;
};
// `rows_are_ids`: the state is a part of the system whose bond partners are ids
// (OutputPart with rows); the frame's bond pairs are then ids too.
io::SnapshotFrame snapshot_frame(const ParticleState& state, const BondSlots& bonds,
                                 const InteractionTable& table, std::int64_t step, double time_s,
                                 SnapshotScratch& scratch, bool rows_are_ids = false);
io::SnapshotFrame snapshot_frame(const Simulation& sim, SnapshotScratch& scratch);
// Writes one snapshot of `part` into `series`: collective where part.sharing is shared;
// nothing where part.state is null.
void write_snapshot_part(io::SnapshotSeries& series, const OutputPart& part, const InteractionTable& table,
                         std::int64_t step, double time_s, SnapshotScratch& scratch);

// Collective. Writes a snapshot of the session's current state (on the writing rank).
void write_snapshot(RunSession& session, SnapshotScratch& scratch);

}  // namespace hvisim
