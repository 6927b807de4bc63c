// `hvisim bench`: runs a bench scene for a fixed number of steps and measures
// particle-steps per second, the time of each phase, and memory per particle.
#pragma once

#include "bench/bench_scene.hpp"
#include "bench/core_round_trip.hpp"
#include "dem/simulation.hpp"
#include "parallel/communicator.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace hvisim {

namespace parallel {
class DistributedSimulation;
}

struct BenchOptions {
  BenchSceneKind scene = BenchSceneKind::aluminium;
  std::size_t particles = 0;  // 0: the reference size (kReferenceParticles)
  std::int64_t steps = 1000;
  BenchBonds bonds = BenchBonds::breaking;
  // Called once after the last step and timed as the output phase (e.g. one snapshot); may be empty.
  std::function<void(const Simulation&)> write_output;
  // The same for a distributed run, called on every rank (collective); may be empty.
  std::function<void(const parallel::DistributedSimulation&)> write_distributed_output;
  // Called every 10 steps with (steps done, simulated time since the start); may be empty.
  std::function<void(std::int64_t, double)> progress;
};

struct BenchResult {
  std::string scene, description;
  std::size_t particles = 0;
  std::int64_t steps = 0;
  int threads = 0;
  double dt_s = 0;
  double setup_s = 0;  // lattice, bonds, first neighbour list and forces
  double stepping_s = 0;
  double output_s = 0;
  double particle_steps_per_second = 0;  // particles * steps / stepping_s
  PhaseTimes phases;                     // stepping_s split by phase
  double bytes_per_particle = 0;         // growth of the peak resident memory over the run / particles
  double engine_bytes_per_particle = 0;  // heap held by the engine's arrays / particles
  double contacts_per_particle = 0;      // neighbour-list entries (bond-slot partners not included)
  double slot_partners_per_particle = 0;
  double bonds_per_particle_start = 0,
         bonds_per_particle_end = 0;  // intact bonds (each counted on both sides)
  std::uint64_t bonds_broken = 0;
  std::size_t neighbor_builds = 0;
  double energy_drift = 0;  // |E_end - E_0| / E_0
  std::string state_checksum;
  // The machine's core-to-core round trip (core_round_trip.hpp), just before and just
  // after the steps; none in a distributed run or on one CPU.
  std::optional<CoreRoundTrip> round_trip_before, round_trip_after;
  // A distributed run (run_bench_distributed): ranks > 1, the phases are the slowest
  // rank's, and these describe the decomposition at the end.
  int ranks = 1;
  double imbalance = 1;         // largest owned count / mean
  double ghosts_per_owned = 0;  // ghost copies held / particles owned, over all ranks
  double communication_s = 0;   // ghost refreshes and redistributions (slowest rank)
  double reductions_s = 0;      // waiting in global reductions (slowest rank; shows imbalance)
  std::size_t redistributions = 0;
  std::size_t rebalances = 0;  // new domains cut (parallel/distributed_simulation.hpp, load balance)
};

BenchResult run_bench(const BenchOptions& options);

// Why `options` cannot run on MPI ranks, or an empty string if they can. Unbreakable
// bonds cannot: a rank's halo must reach its particles' longest bond, which then has no bound.
std::string distributed_refusal(const BenchOptions& options);

// The same scene on the ranks of `comm` with the distributed engine
// (parallel/distributed_simulation.hpp). Collective; every rank gets the result,
// and the state checksum (of the gathered state) is on rank 0 only. Throws
// std::invalid_argument with distributed_refusal's reason where that is not empty.
BenchResult run_bench_distributed(const BenchOptions& options, const parallel::Communicator& comm);

// Bytes per particle to budget for a bench run (engine arrays, set-up, allocator slack).
inline constexpr double kBenchBytesPerParticleBudget = 250;

}  // namespace hvisim
