// The hvisim executable end to end: exit codes, outputs of a run, determinism across threads.
#include "scenario/scenario_loader.hpp"

#include "cli_support.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace hvisim {
namespace {

using namespace hvisim::testing;
namespace fs = std::filesystem;

TEST(Cli, VersionAndHelp) {
  Result r = run_hvisim("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("hvisim 0."), std::string::npos);
  r = run_hvisim("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("run"), std::string::npos);
  EXPECT_NE(r.output.find("check"), std::string::npos);
}

TEST(Cli, UnknownSubcommandOrOptionIsBadInput) {
  EXPECT_EQ(run_hvisim("fly").exit_code, 2);
  EXPECT_EQ(run_hvisim("run").exit_code, 2);
  EXPECT_EQ(run_hvisim("check --no-such-flag x.toml").exit_code, 2);
}

TEST(Cli, CheckDescribesTheRunAsJson) {
  const Result r =
      run_hvisim("check --json " + std::string(HVISIM_SOURCE_DIR) + "/examples/sphere_on_plate.toml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json d = nlohmann::json::parse(r.output);
  EXPECT_GT(d["particles"].get<double>(), 5e4);
  EXPECT_EQ(d["bodies"].size(), 2u);
  EXPECT_EQ(d["bodies"][0]["material"], "Al2017-T4");
  EXPECT_GT(d["dt_s"].get<double>(), 0.0);
  EXPECT_GT(d["steps"].get<double>(), 1000);
  EXPECT_GT(d["memory_estimate_bytes"].get<double>(), 0.0);
  for (const char* key : {"stiffness_N_per_m", "epsilon_J", "failure_strain", "particle_mass_kg"})
    EXPECT_TRUE(d["materials"][0].contains(key)) << key;
}

TEST(Cli, MaterialsListsEveryBuiltInMaterialWithUnitsAndSources) {
  Result r = run_hvisim("materials --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json list = nlohmann::json::parse(r.output);
  ASSERT_EQ(list.size(), 5u);
  EXPECT_EQ(list[0]["name"], "Al6061-T6");
  EXPECT_NEAR(list[0]["density_kg_per_m3"].get<double>(), 2703.0, 1e-9);
  EXPECT_NEAR(list[0]["bulk_modulus_Pa"].get<double>(), 2703.0 * 5240.0 * 5240.0, 1.0);
  for (const auto& m : list) {
    EXPECT_FALSE(m["sources"].get<std::string>().empty()) << m["name"];
    EXPECT_GT(m["yield_strength_Pa"].get<double>(), 1e7) << m["name"];
  }
  EXPECT_TRUE(list[3]["hugoniot_slope_s"].is_null());  // Al2017-T4: no Hugoniot fit known
  r = run_hvisim("materials");
  ASSERT_EQ(r.exit_code, 0);
  for (const char* text : {"Al2017-T4", "kg/m3", "GPa", "docs/materials.md"})
    EXPECT_NE(r.output.find(text), std::string::npos) << text;
}

TEST(Cli, CalibrateRefusesAnUnknownMaterialAndABadSpacing) {
  Result r = run_hvisim("calibrate Al9999");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown material 'Al9999'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Al6061-T6"), std::string::npos) << r.output;  // the list of built-ins
  r = run_hvisim("calibrate Al6061-T6 --spacing 0.1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("positive length"), std::string::npos) << r.output;
  EXPECT_EQ(run_hvisim("calibrate Al6061-T6 --bond plastic").exit_code, 2);
}

TEST(Cli, CalibratedParametersNeedAShippedSetForEveryMaterial) {
  const std::string scenario = std::string(HVISIM_SOURCE_DIR) + "/examples/sphere_on_plate.toml";
  Result r = run_hvisim("check --json " + scenario + " --set model.parameters=calibrated");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json d = nlohmann::json::parse(r.output);
  EXPECT_EQ(d["materials"][1]["material"], "Al6061-T6");
  EXPECT_EQ(d["materials"][1]["mie_n"].get<double>(), 10.0);  // the shipped set's exponents
  r = run_hvisim("check " + scenario + " --set model.parameters=calibrated --set model.lattice=hcp");
  EXPECT_EQ(r.exit_code, 2);  // the shipped sets are for fcc
  EXPECT_NE(r.output.find("no calibrated set for Al2017-T4"), std::string::npos) << r.output;
}

// The default (parameters = "auto") takes each material's shipped set, the derivation where
// none ships (here: on hcp, as for a user material without [material.calibrated]), and says
// which in the JSON and the text.
TEST(Cli, DefaultParametersAreTheShippedSetsAndTheDerivationWhereNoneShips) {
  const std::string scenario = std::string(HVISIM_SOURCE_DIR) + "/examples/sphere_on_plate.toml";
  Result r = run_hvisim("check --json " + scenario);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  nlohmann::json d = nlohmann::json::parse(r.output);
  ASSERT_EQ(d["materials"].size(), 2u);
  EXPECT_EQ(d["materials"][0]["material"], "Al2017-T4");
  EXPECT_EQ(d["materials"][0]["parameters"], "calibrated");
  EXPECT_EQ(d["materials"][1]["parameters"], "calibrated");
  EXPECT_EQ(d["materials"][1]["mie_n"].get<double>(), 10.0);
  r = run_hvisim("check --json " + scenario + " --set model.lattice=hcp");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  d = nlohmann::json::parse(r.output);
  EXPECT_EQ(d["materials"][0]["parameters"], "derived");
  EXPECT_EQ(d["materials"][1]["parameters"], "derived");
  EXPECT_EQ(d["materials"][1]["mie_n"].get<double>(), 12.0);
  r = run_hvisim("check " + scenario + " --set model.parameters=derived");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("repulsion 12-6  (derived)"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("calibrated set"), std::string::npos) << r.output;
  r = run_hvisim("check " + scenario);
  EXPECT_NE(r.output.find("repulsion 10-5  (calibrated set)"), std::string::npos) << r.output;
}

// A user's material file: Al 6061-T6's values (docs/materials.md) under a name of its own,
// so that the quick calibration below covers the built-in route's outputs and the file's.
constexpr const char* kUserMaterialFile = R"([material]
name = "Lab6061"
density = "2703 kg/m^3"
youngs_modulus = "68.9 GPa"
shear_modulus = "26 GPa"
yield_strength = "276 MPa"
bulk_sound_speed = "5240 m/s"
hugoniot_slope = 1.4
tensile_strength = "310 MPa"
elongation_at_break = 0.17
)";

TEST(Cli, CalibrateTakesABuiltInMaterialOrAMaterialFileNotBoth) {
  const fs::path dir = fresh_dir("calibrate_which");
  std::ofstream(dir / "lab.toml") << kUserMaterialFile;
  Result r = run_hvisim("calibrate Al6061-T6 --material-file " + (dir / "lab.toml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("not both"), std::string::npos) << r.output;
  r = run_hvisim("calibrate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--material-file FILE, not neither"), std::string::npos) << r.output;
  std::ofstream(dir / "bad.toml") << "[material]\nname = \"X1\"\n";
  r = run_hvisim("calibrate --material-file " + (dir / "bad.toml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("bad.toml: [material] is missing required key 'density'"), std::string::npos)
      << r.output;
  fs::remove_all(dir);
}

// The one quick calibration of the default suite (a minute on one core): a material file's,
// whose outputs are the built-in route's plus NAME.material.toml; then a run with its set.
TEST(Cli, QuickCalibrationOfAMaterialFileWritesTheJsonKeysItsSetsAndTheHugoniotCsv) {
  const fs::path dir = fresh_dir("calibrate_file");
  std::ofstream(dir / "lab.toml") << kUserMaterialFile;
  const fs::path calib = dir / "calib";
  Result r = run_hvisim("calibrate --material-file " + (dir / "lab.toml").string() +
                        " --bond ductile --quick --json -o " + calib.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(calib / "calibration.json"));
  for (const char* key : {"material", "spacing_m", "lattice", "bond_model", "parameters", "targets",
                          "measured", "hugoniot_points"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"c0_m_s", "s", "bulk_modulus_Pa", "spall_strength_Pa", "yield_stress_Pa",
                          "tensile_strength_Pa", "failure_strain"}) {
    EXPECT_TRUE(j["targets"].contains(key)) << key;
    EXPECT_TRUE(j["measured"].contains(key)) << key;
  }
  EXPECT_EQ(j["material"], "Lab6061");
  EXPECT_DOUBLE_EQ(j["targets"]["c0_m_s"].get<double>(), 5240.0);
  EXPECT_EQ(j["hugoniot_points"].size(), 3u);
  EXPECT_GT(j["hugoniot_points"][0]["us_m_s"].get<double>(), 4000.0);
  EXPECT_EQ(j["parameters"]["exponents"].size(), 2u);
  const std::string set = read_file(calib / "Lab6061.calibrated.toml");
  for (const char* key : {"[model]", "mie_n =", "mie_m =", "stiffness =", "bond = \"ductile\""})
    EXPECT_NE(set.find(key), std::string::npos) << key;
  EXPECT_TRUE(fs::exists(calib / "hugoniot.csv"));
  const std::string material_file = read_file(calib / "Lab6061.material.toml");
  for (const char* key : {"[material]", "name = \"Lab6061\"", "density = 2703.0", "[material.calibrated]",
                          "stiffness_factor =", "provenance = \"hvisim calibrate --material-file lab.toml"})
    EXPECT_NE(material_file.find(key), std::string::npos) << key << "\n" << material_file;

  // The file's own set in a run: the plate takes it by material_file (relative to the scenario).
  std::string text = kTinyScenario;
  const std::string plate_material = "material = \"Al6061-T6\"";
  text.replace(text.find(plate_material), plate_material.size(),
               "material_file = \"calib/Lab6061.material.toml\"");
  const fs::path scenario = write_scenario(dir, text);
  const std::string calibrated =
      " --set model.parameters=calibrated --set model.bond=ductile --set projectile.material=Al6061-T6";
  r = run_hvisim("check --json " + scenario.string() + calibrated);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json check = nlohmann::json::parse(r.output);
  ASSERT_EQ(check["materials"].size(), 2u);
  EXPECT_EQ(check["materials"][1]["material"], "Lab6061");
  EXPECT_EQ(check["materials"][1]["mie_n"].get<double>(), j["parameters"]["exponents"][0].get<double>());
  // The set gives back the calibrated model, the failure strain the tension test left included.
  const double failure_strain = j["parameters"]["failure_strain"].get<double>();
  EXPECT_NEAR(j["parameters"]["failure_strain_factor"].get<double>(), failure_strain / 0.17, 1e-12);
  EXPECT_NEAR(check["materials"][1]["failure_strain"].get<double>(), failure_strain, 1e-6 * failure_strain);
  r = run_hvisim("run " + scenario.string() + calibrated + " -q -o " + (dir / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string resolved = read_file(dir / "run" / "scenario.resolved.toml");
  EXPECT_NE(resolved.find("[[material]]\nname = \"Lab6061\""), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("[material.calibrated]"), std::string::npos) << resolved;
  // The run folder stands alone: it resumes and analyses without the material file.
  fs::remove_all(calib);
  r = run_hvisim("analyze " + (dir / "run").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  fs::remove_all(dir);
}

TEST(Cli, BadScenarioExitsWithTwoNamesTheProblemAndStartsNothing) {
  const fs::path dir = fresh_dir("bad");
  std::string text = kTinyScenario;
  const std::string good = "speed = \"4 km/s\"";
  text.replace(text.find(good), good.size(), "speed = \"4 mm\"");
  const fs::path file = write_scenario(dir, text);
  const Result r = run_hvisim("run " + file.string() + " -o " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("projectile.speed"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_EQ(run_hvisim("check " + (dir / "missing.toml").string()).exit_code, 2);
}

TEST(Cli, RunWritesEveryOutputAndIsBitwiseIdenticalOnOneAndTwoThreads) {
  const fs::path dir = fresh_dir("run");
  const fs::path file = write_scenario(dir, kTinyScenario);
  std::string checksum[2];
  for (int threads : {1, 2}) {
    const fs::path out = dir / ("out" + std::to_string(threads));
    const Result r =
        run_hvisim("run " + file.string() + " -q -j " + std::to_string(threads) + " -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const nlohmann::json s = nlohmann::json::parse(read_file(out / "summary.json"));
    for (const char* key : {"particles", "bonds_initial", "bonds_broken", "steps", "dt_s", "simulated_time_s",
                            "wall_time_s", "threads", "particle_steps_per_second", "energy_initial_J",
                            "energy_max_relative_drift", "momentum_relative_error", "state_checksum"})
      EXPECT_TRUE(s.contains(key)) << key;
    EXPECT_EQ(s["threads"], threads);
    EXPECT_LT(s["energy_max_relative_drift"].get<double>(), 1e-3);
    EXPECT_LT(s["momentum_relative_error"].get<double>(), 1e-9);
    checksum[threads - 1] = s["state_checksum"];

    const std::string energy = read_file(out / "energy.csv");
    EXPECT_EQ(energy.rfind("time_s,kinetic_J,pair_J,bond_J,broken_J,plastic_J,total_J,", 0), 0u);
    EXPECT_GT(std::count(energy.begin(), energy.end(), '\n'), 10);
    EXPECT_TRUE(fs::exists(out / "snapshots" / "snapshots.xdmf"));
    EXPECT_TRUE(fs::exists(out / "snapshots" / "snapshot_000003.h5"));

    // The resolved scenario reads back as the same scenario.
    const Scenario original = load_scenario_file(file);
    const Scenario resolved = load_scenario_file(out / "scenario.resolved.toml");
    EXPECT_EQ(resolved.model.spacing_m, original.model.spacing_m);
    EXPECT_EQ(resolved.projectile.speed_m_per_s, original.projectile.speed_m_per_s);
    EXPECT_EQ(resolved.plates[0].thickness_m, original.plates[0].thickness_m);
  }
  EXPECT_EQ(checksum[0], checksum[1]);
}

TEST(Cli, SetOverridesAScenarioValue) {
  const fs::path dir = fresh_dir("set");
  const fs::path file = write_scenario(dir, kTinyScenario);
  const Result r = run_hvisim("check --json " + file.string() + " --set model.failure_strain=0.08");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(r.output)["materials"][0]["failure_strain"].get<double>(), 0.08);
  EXPECT_EQ(run_hvisim("check " + file.string() + " --set model.spacingg=1mm").exit_code, 2);
}

}  // namespace
}  // namespace hvisim
