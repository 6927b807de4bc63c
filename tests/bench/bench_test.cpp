// The benchmark: the fixed scenes (particle counts, LJ table), what run_bench
// reports, the process memory figures behind bytes per particle, and the
// `hvisim bench` command line with its JSON output.
#include "bench/bench_run.hpp"
#include "bench/bench_scene.hpp"
#include "core/process_memory.hpp"
#include "materials/model_parameters.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hvisim {
namespace {

namespace fs = std::filesystem;

std::size_t count_body(const ParticleState& s, int body) {
  std::size_t n = 0;
  for (std::int32_t b : s.body) n += b == body;
  return n;
}

TEST(BenchScene, LammpsReferenceSceneHasTheDecksParticlesAndLjTable) {
  const BenchScene b = make_bench_scene(BenchSceneKind::lammps, 0);
  const ParticleState& s = b.particles.state;
  EXPECT_EQ(b.name, "lammps");
  EXPECT_EQ(s.size(), kReferenceParticles);
  EXPECT_EQ(s.size(), 220948u);
  EXPECT_EQ(count_body(s, 0), 17309u);   // the sphere of R = 16 sigma
  EXPECT_EQ(count_body(s, 1), 203639u);  // the 140 x 140 x 10 sigma plate
  const InteractionTable& t = b.table;
  const double r0 = kLjMinimumOverSigma;  // 2^(1/6) sigma with sigma = 1 m
  ASSERT_EQ(t.material_count, 1);
  // Values set from decimal constants: exact up to the rounding of one division.
  EXPECT_DOUBLE_EQ(t.r0_m, r0);
  EXPECT_EQ(t.sigma_m, 1.0);
  EXPECT_EQ(t.epsilon(0, 0), 1.0);
  EXPECT_EQ(t.mass_kg[0], 1.0);
  EXPECT_DOUBLE_EQ(t.stiffness_N_per_m[0], 72.0 / (r0 * r0));
  EXPECT_DOUBLE_EQ(t.failure_length_m[0], 1.05 * r0);
  EXPECT_DOUBLE_EQ(t.list_cutoff_m, 1.3 * r0);
  EXPECT_EQ(b.dt_s, 0.002);
  EXPECT_EQ(b.skin_fraction, 0.3);
  // The sphere flies at 5 sigma/tau along +z, the plate is at rest.
  EXPECT_EQ(s.vz_m_per_s[0], 5.0);
  EXPECT_EQ(s.vz_m_per_s[s.size() - 1], 0.0);
  // Interior FCC particles have 12 bonds, surfaces fewer: between 10 and 12 at the reference size.
  EXPECT_LT(static_cast<double>(2 * b.particles.bond_count) / static_cast<double>(s.size()), 12.0);
  EXPECT_GT(static_cast<double>(2 * b.particles.bond_count) / static_cast<double>(s.size()), 10.0);
}

TEST(BenchScene, ScaledScenesHaveAboutTheTargetCountAndBothScenesTheSameLattice) {
  const BenchScene al = make_bench_scene(BenchSceneKind::aluminium, 5000);
  const BenchScene lj = make_bench_scene(BenchSceneKind::lammps, 5000);
  EXPECT_EQ(al.name, "aluminium");
  EXPECT_GE(al.particles.state.size(), 3000u);
  EXPECT_LE(al.particles.state.size(), 8000u);
  // The same geometry in units of sigma: the same particles body by body, and the same bonds.
  EXPECT_EQ(al.particles.state.size(), lj.particles.state.size());
  EXPECT_EQ(count_body(al.particles.state, 0), count_body(lj.particles.state, 0));
  EXPECT_EQ(al.particles.bond_count, lj.particles.bond_count);
  EXPECT_EQ(al.table.r0_m, 1e-4);
  EXPECT_GT(al.dt_s, 0.0);
  EXPECT_EQ(al.particles.state.vz_m_per_s[0], 5000.0);
  EXPECT_THROW(parse_bench_scene("nonsense"), std::invalid_argument);
  EXPECT_EQ(parse_bench_scene("lammps"), BenchSceneKind::lammps);
  EXPECT_EQ(parse_bench_scene("aluminium"), BenchSceneKind::aluminium);
}

void expect_sane(const BenchResult& r, std::int64_t steps) {
  EXPECT_GT(r.particles, 2000u);
  EXPECT_EQ(r.steps, steps);
  EXPECT_GE(r.threads, 1);
  EXPECT_GT(r.particle_steps_per_second, 0.0);
  EXPECT_GT(r.stepping_s, 0.0);
  const PhaseTimes& p = r.phases;
  EXPECT_GE(p.integration_s, 0.0);
  EXPECT_GE(p.neighbor_build_s, 0.0);
  EXPECT_GE(p.bond_forces_s, 0.0);
  EXPECT_GE(p.contact_forces_s, 0.0);
  // The phases are parts of the stepping interval; 5 % slack covers the clock reads around them.
  EXPECT_LE(p.integration_s + p.neighbor_build_s + p.bond_forces_s + p.contact_forces_s, 1.05 * r.stepping_s);
  EXPECT_GT(r.engine_bytes_per_particle, 100.0);
  EXPECT_LT(r.engine_bytes_per_particle, 1000.0);
  EXPECT_GE(r.bytes_per_particle, 0.0);
  // 20 steps of the first contact: the audit holds far better than the acceptance bound 1e-3.
  EXPECT_LT(r.energy_drift, 1e-3);
  // 12 inside the FCC lattice, fewer on the surfaces; a scene of a few thousand
  // particles is mostly surface (the plate is 4 layers thick): about 9.0 at 3,000.
  EXPECT_GT(r.bonds_per_particle_start, 8.0);
  EXPECT_LT(r.bonds_per_particle_start, 12.0);
  EXPECT_LE(r.bonds_per_particle_end, r.bonds_per_particle_start);
  EXPECT_GE(r.neighbor_builds, 1u);
  // Slots are filled once at t = 0, all intact then, and keep their partners when bonds break.
  EXPECT_NEAR(r.slot_partners_per_particle, r.bonds_per_particle_start, 1e-12);
  EXPECT_EQ(r.state_checksum.size(), 16u);
}

TEST(BenchRun, ReportsSpeedPhasesMemoryAndEnergyForBothScenes) {
  for (BenchSceneKind kind : {BenchSceneKind::aluminium, BenchSceneKind::lammps}) {
    BenchOptions o;
    o.scene = kind;
    // 3,000: the sphere's leading particle is on the shot line over a plate
    // particle, so first contact comes within the 20 steps (at step 3 or 4).
    o.particles = 3000;
    o.steps = 20;
    int output_calls = 0;
    o.write_output = [&](const Simulation& sim) {
      ++output_calls;
      EXPECT_EQ(sim.steps_done(), 20);
    };
    const BenchResult r = run_bench(o);
    SCOPED_TRACE(r.scene);
    expect_sane(r, 20);
    // The same scene as make_bench_scene builds, with its bonds.
    const BenchScene scene = make_bench_scene(kind, 3000);
    EXPECT_EQ(r.particles, scene.particles.state.size());
    EXPECT_DOUBLE_EQ(r.bonds_per_particle_start, 2.0 * static_cast<double>(scene.particles.bond_count) /
                                                     static_cast<double>(r.particles));
    EXPECT_EQ(r.dt_s, scene.dt_s);
    // The steps include the contact: the audit saw pair energy change, not a free flight.
    EXPECT_GT(r.energy_drift, 0.0);
    EXPECT_EQ(output_calls, 1);
    EXPECT_GE(r.output_s, 0.0);
  }
}

TEST(BenchRun, UnbreakableBondsHoldWhereTheModelsBondsBreak) {
  // 100 steps of the 3,000-particle lammps scene: the impact breaks 40 bonds.
  const auto run = [](BenchBonds bonds) {
    BenchOptions o;
    o.scene = BenchSceneKind::lammps;
    o.particles = 3000;
    o.steps = 100;
    o.bonds = bonds;
    return run_bench(o);
  };
  const BenchResult breaking = run(BenchBonds::breaking), unbreakable = run(BenchBonds::unbreakable),
                    none = run(BenchBonds::none);
  EXPECT_EQ(breaking.scene, "lammps");
  EXPECT_EQ(unbreakable.scene, "lammps-unbreakable");
  EXPECT_EQ(none.scene, "lammps-no-bonds");
  EXPECT_GT(breaking.bonds_broken, 10u);
  EXPECT_LT(breaking.bonds_per_particle_end, breaking.bonds_per_particle_start);
  // The same bonds at the start, and every one still intact at the end.
  EXPECT_EQ(unbreakable.bonds_per_particle_start, breaking.bonds_per_particle_start);
  EXPECT_EQ(unbreakable.bonds_broken, 0u);
  EXPECT_EQ(unbreakable.bonds_per_particle_end, unbreakable.bonds_per_particle_start);
  EXPECT_LT(unbreakable.energy_drift, 1e-3);
  EXPECT_EQ(none.bonds_per_particle_start, 0.0);
  EXPECT_EQ(none.slot_partners_per_particle, 0.0);
  const BenchScene scene = make_bench_scene(BenchSceneKind::lammps, 3000, BenchBonds::unbreakable);
  EXPECT_TRUE(std::isinf(scene.table.failure_length_m[0]));
}

TEST(BenchRun, UnbreakableBondsAreRefusedOnRanks) {
  BenchOptions o;
  o.scene = BenchSceneKind::lammps;
  o.particles = 3000;
  o.bonds = BenchBonds::unbreakable;
  EXPECT_THROW(run_bench_distributed(o, parallel::Communicator::world()), std::invalid_argument);
}

TEST(BenchRun, IsDeterministicForTheSameOptions) {
  BenchOptions o;
  o.scene = BenchSceneKind::lammps;
  o.particles = 3000;
  o.steps = 10;
  const BenchResult a = run_bench(o);
  const BenchResult b = run_bench(o);
  EXPECT_EQ(a.particles, b.particles);
  EXPECT_EQ(a.state_checksum, b.state_checksum);
  EXPECT_EQ(a.bonds_broken, b.bonds_broken);
}

TEST(ProcessMemory, ResidentAndPeakGrowWhenFiftyMegabytesAreTouched) {
  const std::size_t before = resident_bytes();
  ASSERT_GT(before, 0u);
  EXPECT_GE(peak_resident_bytes(), before);
  constexpr std::size_t kBytes = 50u << 20;
  std::unique_ptr<char[]> block(new char[kBytes]);
  for (std::size_t k = 0; k < kBytes; k += 4096) block[k] = static_cast<char>(k);
  std::memset(block.get(), 1, kBytes);  // every page resident
  const std::size_t touched = resident_bytes();
  const std::size_t peak = peak_resident_bytes();
  EXPECT_GE(peak, touched);
  // At least 40 of the 50 MB are now counted (figures are in whole kB).
  EXPECT_GE(touched, before + (40u << 20)) << "before " << before << " touched " << touched;
  volatile char keep = block[kBytes - 1];
  (void)keep;
  block.reset();
  // A reset of the peak brings it down to the current resident size, where the kernel
  // allows it. (Whether the freed block has left the process depends on the allocator:
  // AddressSanitizer keeps freed memory in quarantine.)
  if (reset_peak_resident()) {
    EXPECT_LE(peak_resident_bytes(), resident_bytes() + (4u << 20));
  }
  EXPECT_GE(peak_resident_bytes(), resident_bytes() / 2);  // both read sensibly after a reset
}

// Runs the hvisim executable with stdout and stderr into separate files.
struct CliRun {
  int exit_code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CliRun run_hvisim(const std::string& args) {
  const fs::path dir = fs::temp_directory_path() / ("hvisim_bench_cli_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd =
      std::string(HVISIM_BINARY) + " " + args + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  fs::remove_all(dir);
  return r;
}

TEST(BenchCli, JsonHasTheMeasuredFiguresAsNumbers) {
  const CliRun r = run_hvisim("bench --particles 3000 --steps 20 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // --json: no progress on stderr
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(r.out)) << r.out;
  for (const char* key : {"particles", "steps", "threads", "particle_steps_per_second", "bytes_per_particle",
                          "engine_bytes_per_particle", "stepping_s", "energy_drift"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    EXPECT_TRUE(j[key].is_number()) << key;
  }
  EXPECT_EQ(j["steps"].get<int>(), 20);
  EXPECT_GT(j["particles"].get<double>(), 2000);
  EXPECT_LT(j["particles"].get<double>(), 5000);
  EXPECT_GE(j["threads"].get<int>(), 1);
  EXPECT_GT(j["particle_steps_per_second"].get<double>(), 0.0);
  EXPECT_EQ(j["scene"], "aluminium");  // the default scene
  ASSERT_TRUE(j.contains("phases"));
  ASSERT_TRUE(j["phases"].is_object());
  for (const char* key : {"bond_forces", "contact_forces", "neighbor_build", "integration", "output"}) {
    ASSERT_TRUE(j["phases"].contains(key)) << key;
    EXPECT_TRUE(j["phases"][key].is_number()) << key;
    EXPECT_GE(j["phases"][key].get<double>(), 0.0) << key;
  }
  EXPECT_GT(j["phases"]["output"].get<double>(), 0.0);  // one snapshot is written and timed by default
  // The core-to-core round trip: null on one CPU, else the two CPUs and two times in ns.
  ASSERT_TRUE(j.contains("core_round_trip_ns"));
  const nlohmann::json& trip = j["core_round_trip_ns"];
  if (!trip.is_null()) {
    ASSERT_TRUE(trip["cpus"].is_array());
    EXPECT_EQ(trip["cpus"].size(), 2u);
    EXPECT_GT(trip["before_steps"].get<double>(), 0.0);
    EXPECT_GT(trip["after_steps"].get<double>(), 0.0);
  }
}

TEST(BenchCli, UnknownSceneIsBadInput) {
  // CLI11's IsMember check rejects the name while parsing: exit code 2 (main.cpp), no run.
  const CliRun r = run_hvisim("bench --scene nonsense --particles 3000 --steps 1 --json");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("nonsense"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty() || r.out.find("particle_steps_per_second") == std::string::npos) << r.out;
  EXPECT_EQ(run_hvisim("bench --particles 10").exit_code, 2);  // below the range's 100
  EXPECT_EQ(run_hvisim("bench --steps 0").exit_code, 2);       // not a positive number
}

TEST(BenchCli, UnbreakableAndNoBondsNameTheirScenesAndExcludeEachOther) {
  const CliRun u =
      run_hvisim("bench --scene lammps --unbreakable --particles 3000 --steps 5 --json --no-output");
  ASSERT_EQ(u.exit_code, 0) << u.out << u.err;
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(u.out)) << u.out;
  EXPECT_EQ(j["scene"], "lammps-unbreakable");
  EXPECT_EQ(j["bonds_broken"].get<int>(), 0);
  const CliRun both = run_hvisim("bench --unbreakable --no-bonds --particles 3000 --steps 5");
  EXPECT_EQ(both.exit_code, 2) << both.out << both.err;
  EXPECT_NE(both.err.find("exclude each other"), std::string::npos) << both.err;
}

TEST(BenchCli, AScenePastTheAvailableMemoryIsRefusedBeforeBuilding) {
  // 4e9 particles at ~250 B each is 1 TB: refused at once with the figures, exit code 2.
  const CliRun r = run_hvisim("bench --particles 4000000000 --steps 1");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("needs about"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("GB of memory is available"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace hvisim
