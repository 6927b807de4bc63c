// hvisim bench: the fixed impact scene, timed. Prints a table, or JSON with --json.
#include "app/commands.hpp"
#include "app/output_part.hpp"
#include "app/progress.hpp"
#include "app/run_session.hpp"

#include "bench/bench_run.hpp"
#include "core/process_memory.hpp"
#include "io/snapshot_writer.hpp"
#include "parallel/shared_output.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <system_error>

namespace hvisim {
namespace {

// {"cpus": [a, b], "before_steps": ns, "after_steps": ns}, or null where not measured.
nlohmann::ordered_json round_trip_json(const BenchResult& r) {
  if (!r.round_trip_before || !r.round_trip_after) return nullptr;
  nlohmann::ordered_json j;
  j["cpus"] = {r.round_trip_before->cpu_a, r.round_trip_before->cpu_b};
  j["before_steps"] = r.round_trip_before->round_trip_ns;
  j["after_steps"] = r.round_trip_after->round_trip_ns;
  return j;
}

nlohmann::ordered_json to_json(const BenchResult& r) {
  nlohmann::ordered_json j;
  j["scene"] = r.scene;
  j["description"] = r.description;
  j["particles"] = r.particles;
  j["steps"] = r.steps;
  j["threads"] = r.threads;
  j["dt_s"] = r.dt_s;
  j["particle_steps_per_second"] = r.particle_steps_per_second;
  j["bytes_per_particle"] = r.bytes_per_particle;
  j["engine_bytes_per_particle"] = r.engine_bytes_per_particle;
  j["phases"] = {{"bond_forces", r.phases.bond_forces_s},
                 {"contact_forces", r.phases.contact_forces_s},
                 {"neighbor_build", r.phases.neighbor_build_s},
                 {"integration", r.phases.integration_s},
                 {"output", r.output_s}};
  j["setup_s"] = r.setup_s;
  j["stepping_s"] = r.stepping_s;
  j["contacts_per_particle"] = r.contacts_per_particle;
  j["slot_partners_per_particle"] = r.slot_partners_per_particle;
  j["bonds_per_particle_start"] = r.bonds_per_particle_start;
  j["bonds_per_particle_end"] = r.bonds_per_particle_end;
  j["bonds_broken"] = r.bonds_broken;
  j["neighbor_builds"] = r.neighbor_builds;
  j["energy_drift"] = r.energy_drift;
  j["state_checksum"] = r.state_checksum;
  j["core_round_trip_ns"] = round_trip_json(r);
  j["ranks"] = r.ranks;
  if (r.ranks > 1)
    j["distributed"] = {{"imbalance", r.imbalance},
                        {"ghosts_per_owned", r.ghosts_per_owned},
                        {"communication_s", r.communication_s},
                        {"reductions_s", r.reductions_s},
                        {"redistributions", r.redistributions},
                        {"rebalances", r.rebalances}};
  return j;
}

void print_distributed_table(const BenchResult& r) {
  fmt::print("scene      {}: {}\n", r.scene, r.description);
  fmt::print("particles  {}   steps {}   ranks {} x {} threads   dt {:.4g} s\n", r.particles, r.steps,
             r.ranks, r.threads, r.dt_s);
  fmt::print("speed      {:.3f} M particle-steps/s ({:.4g} s for the steps, {:.3g} s setup)\n",
             r.particle_steps_per_second / 1e6, r.stepping_s, r.setup_s);
  const auto share = [&](double s) { return r.stepping_s > 0 ? 100.0 * s / r.stepping_s : 0.0; };
  fmt::print("phases     force pass      {:8.3f} s  {:5.1f} %   (slowest rank in each phase)\n",
             r.phases.bond_forces_s, share(r.phases.bond_forces_s));
  fmt::print("           integration     {:8.3f} s  {:5.1f} %\n", r.phases.integration_s,
             share(r.phases.integration_s));
  fmt::print("           communication   {:8.3f} s  {:5.1f} %  ({} redistributions)\n", r.communication_s,
             share(r.communication_s), r.redistributions);
  fmt::print("           reductions      {:8.3f} s  {:5.1f} %  (includes waiting for slower ranks)\n",
             r.reductions_s, share(r.reductions_s));
  fmt::print("           output          {:8.3f} s  (one snapshot after the steps, {})\n", r.output_s,
             parallel::SharedOutput::available() ? "every rank writing its own particles"
                                                 : "gathered and written by rank 0");
  fmt::print(
      "domains    imbalance {:.3f} (largest / mean owned), {:.3f} ghosts per particle, {} rebalances\n",
      r.imbalance, r.ghosts_per_owned, r.rebalances);
  fmt::print(
      "memory     {:.0f} bytes/particle peak resident growth, all ranks (each builds the whole scene)\n",
      r.bytes_per_particle);
  fmt::print("check      energy drift {:.2e}, {} bonds broke, state checksum {}\n", r.energy_drift,
             r.bonds_broken, r.state_checksum);
}

void print_table(const BenchResult& r) {
  if (r.ranks > 1) return print_distributed_table(r);
  fmt::print("scene      {}: {}\n", r.scene, r.description);
  fmt::print("particles  {}   steps {}   threads {}   dt {:.4g} s\n", r.particles, r.steps, r.threads,
             r.dt_s);
  fmt::print("speed      {:.3f} M particle-steps/s ({:.4g} s for the steps, {:.3g} s setup)\n",
             r.particle_steps_per_second / 1e6, r.stepping_s, r.setup_s);
  fmt::print(
      "memory     {:.0f} bytes/particle peak resident growth, {:.0f} bytes/particle in engine arrays\n",
      r.bytes_per_particle, r.engine_bytes_per_particle);
  const auto share = [&](double s) { return r.stepping_s > 0 ? 100.0 * s / r.stepping_s : 0.0; };
  fmt::print("phases     bond forces     {:8.3f} s  {:5.1f} %\n", r.phases.bond_forces_s,
             share(r.phases.bond_forces_s));
  fmt::print("           contact forces  {:8.3f} s  {:5.1f} %\n", r.phases.contact_forces_s,
             share(r.phases.contact_forces_s));
  fmt::print("           neighbour build {:8.3f} s  {:5.1f} %  ({} builds)\n", r.phases.neighbor_build_s,
             share(r.phases.neighbor_build_s), r.neighbor_builds);
  fmt::print("           integration     {:8.3f} s  {:5.1f} %\n", r.phases.integration_s,
             share(r.phases.integration_s));
  fmt::print("           output          {:8.3f} s  (one snapshot, after the steps)\n", r.output_s);
  fmt::print(
      "per        {:.2f} contacts, {:.2f} bond-slot partners, {:.2f} -> {:.2f} intact bonds; {} bonds "
      "broke\n",
      r.contacts_per_particle, r.slot_partners_per_particle, r.bonds_per_particle_start,
      r.bonds_per_particle_end, r.bonds_broken);
  fmt::print("check      energy drift {:.2e}, state checksum {}\n", r.energy_drift, r.state_checksum);
  if (r.round_trip_before && r.round_trip_after)
    fmt::print(
        "machine    a cache line from CPU {} to CPU {} and back: {:.0f} ns before the steps, {:.0f} ns "
        "after\n",
        r.round_trip_before->cpu_a, r.round_trip_before->cpu_b, r.round_trip_before->round_trip_ns,
        r.round_trip_after->round_trip_ns);
}

}  // namespace

int bench_command(const BenchCommandOptions& options) {
  BenchOptions o;
  try {
    o.scene = parse_bench_scene(options.scene);
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "hvisim bench: {}\n", e.what());
    return kExitBadInput;
  }
  o.particles = options.particles;
  o.steps = options.steps;
  if (!options.bonds && options.unbreakable) {
    fmt::print(stderr, "hvisim bench: --no-bonds and --unbreakable exclude each other\n");
    return kExitBadInput;
  }
  o.bonds = !options.bonds        ? BenchBonds::none
            : options.unbreakable ? BenchBonds::unbreakable
                                  : BenchBonds::breaking;
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const std::size_t particles = options.particles ? options.particles : kReferenceParticles;
  const double needed_bytes = kBenchBytesPerParticleBudget * static_cast<double>(particles);
  const std::size_t available = available_memory_bytes();
  if (available > 0 && needed_bytes > static_cast<double>(available)) {
    fmt::print(stderr,
               "hvisim bench: --particles {} needs about {:.1f} GB ({:.0f} bytes per particle), but only "
               "{:.1f} GB of memory is available\n",
               particles, needed_bytes / 1e9, kBenchBytesPerParticleBudget,
               static_cast<double>(available) / 1e9);
    return kExitBadInput;
  }
  std::optional<Progress> progress;
  if (!options.json && parallel::Communicator::world().rank() == 0)
    o.progress = [&](std::int64_t done, double time_s) {
      if (!progress)
        progress.emplace(o.steps, time_s * static_cast<double>(o.steps) / static_cast<double>(done), false,
                         stderr, done);
      if (done < o.steps)
        progress->update(done, time_s);
      else
        progress->finish(done, time_s);
    };
  // The output phase writes one snapshot into a temporary folder (named after rank 0's
  // process, the same on every rank), removed afterwards.
  const parallel::Communicator world = parallel::Communicator::world();
  const bool distributed = world.size() > 1;
  if (const std::string refusal = distributed_refusal(o); distributed && !refusal.empty()) {
    if (world.rank() == 0) fmt::print(stderr, "hvisim bench: {}\n", refusal);
    return kExitBadInput;
  }
  const std::filesystem::path out_dir =
      std::filesystem::temp_directory_path() /
      fmt::format("hvisim-bench-{}", world.broadcast_value(static_cast<long>(::getpid()), 0));
  const std::vector<std::string> body_names{"projectile", "plate1"};
  const std::vector<std::string> material_names{o.scene == BenchSceneKind::lammps ? "lj" : "Al6061-T6"};
  if (options.output && !distributed)
    o.write_output = [&](const Simulation& sim) {
      io::SnapshotSeries series(out_dir, body_names, material_names);
      SnapshotScratch scratch;
      series.write(snapshot_frame(sim, scratch));
    };
  if (options.output && distributed)  // every rank its own particles (shared files), or rank 0 alone
    o.write_distributed_output = [&](const parallel::DistributedSimulation& sim) {
      DistributedOutput output(sim);
      io::SnapshotSeries series(out_dir, body_names, material_names);
      SnapshotScratch scratch;
      write_snapshot_part(series, output.part(sim), sim.table(), sim.steps_done(), sim.time_s(), scratch);
    };
  BenchResult r;
  try {
    r = distributed ? run_bench_distributed(o, world) : run_bench(o);
  } catch (const std::exception& e) {
    std::error_code ignored;
    std::filesystem::remove_all(out_dir, ignored);
    if (distributed) {
      fmt::print(stderr, "hvisim bench: rank {} of {}: {}\n", world.rank(), world.size(), e.what());
      world.abort(kExitRunFailed);  // the other ranks wait in a collective: end them too
    }
    fmt::print(stderr, "hvisim bench: {}\n", e.what());
    return kExitRunFailed;
  }
  std::error_code ignored;
  if (world.rank() == 0) std::filesystem::remove_all(out_dir, ignored);  // rank 0 commits the file last
  if (world.rank() != 0) return kExitOk;
  if (options.json)
    fmt::print("{}\n", to_json(r).dump(2));
  else
    print_table(r);
  return kExitOk;
}

}  // namespace hvisim
