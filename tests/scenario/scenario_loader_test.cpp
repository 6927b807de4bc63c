// Loading scenario files: SI values, defaults, error messages, and the resolved round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "scenario/scenario_loader.hpp"
#include "scenario_test_support.hpp"

namespace hvisim {
namespace {

using testing_support::any_contains;
using testing_support::expect_same_scenario;
using testing_support::joined;
using testing_support::kExampleScenario;
using testing_support::load_errors;
using testing_support::replaced;

constexpr double kDegree = std::numbers::pi / 180.0;

Scenario load(std::string_view text) { return load_scenario_string(text, "test.toml", {}, "/base"); }

TEST(ScenarioLoader, ExampleParsesToSiValues) {
  const Scenario scenario = load(kExampleScenario);
  EXPECT_EQ(scenario.projectile.shape, ProjectileShape::sphere);
  EXPECT_DOUBLE_EQ(scenario.projectile.diameter_m, 9.53e-3);
  EXPECT_EQ(scenario.projectile.material, "Al2017-T4");
  EXPECT_DOUBLE_EQ(scenario.projectile.speed_m_per_s, 6700.0);
  EXPECT_EQ(scenario.projectile.obliquity_rad, 0.0);
  EXPECT_EQ(scenario.projectile.pitch_rad, 0.0);
  ASSERT_EQ(scenario.plates.size(), 1u);
  EXPECT_DOUBLE_EQ(scenario.plates[0].thickness_m, 2e-3);
  EXPECT_DOUBLE_EQ(scenario.plates[0].width_m, 40e-3);
  EXPECT_EQ(scenario.plates[0].material, "Al6061-T6");
  EXPECT_EQ(scenario.plates[0].gap_m, 0.0);
  EXPECT_EQ(scenario.plates[0].edge, PlateEdge::free);
  EXPECT_EQ(scenario.model.method, Method::dem);
  EXPECT_DOUBLE_EQ(scenario.model.spacing_m, 0.2e-3);
  EXPECT_EQ(scenario.model.lattice, LatticeType::fcc);
  EXPECT_DOUBLE_EQ(scenario.run.end_time_s, 10e-6);
  EXPECT_FALSE(scenario.run.dt_s.has_value());
  EXPECT_DOUBLE_EQ(scenario.run.snapshot_every_s, 1e-6);
  EXPECT_EQ(scenario.output.dir, std::filesystem::path("/base/runs/sphere_on_plate"));
  EXPECT_TRUE(scenario.source_file.empty());
}

TEST(ScenarioLoader, DefaultsForOptionalKeys) {
  const Scenario scenario = load(R"(
[projectile]
diameter = "1 mm"
material = "al 6061-t6"
speed = "3 km/s"
[[plate]]
thickness = "1 mm"
width = "10 mm"
material = "AA2024-T3"
[model]
spacing = "0.1 mm"
[run]
end_time = "5 us"
)");
  EXPECT_EQ(scenario.projectile.shape, ProjectileShape::sphere);
  EXPECT_EQ(scenario.projectile.material, "Al6061-T6");  // canonical name
  EXPECT_EQ(scenario.plates[0].material, "Al2024-T3");
  EXPECT_EQ(scenario.projectile.obliquity_rad, 0.0);
  EXPECT_EQ(scenario.projectile.pitch_rad, 0.0);
  EXPECT_EQ(scenario.plates[0].gap_m, 0.0);
  EXPECT_EQ(scenario.plates[0].edge, PlateEdge::free);
  EXPECT_EQ(scenario.model.lattice, LatticeType::fcc);
  EXPECT_EQ(scenario.model.parameters, ParameterSource::automatic);  // parameters = "auto"
  EXPECT_EQ(scenario.model.bond, BondModel::brittle);
  EXPECT_FALSE(scenario.model.stiffness_N_per_m || scenario.model.epsilon_J || scenario.model.sigma_m ||
               scenario.model.failure_strain || scenario.model.mass_kg);
  EXPECT_EQ(scenario.model.skin_fraction, 0.3);
  EXPECT_EQ(scenario.model.dt_safety, 0.05);
  EXPECT_EQ(scenario.model.max_step_fraction, 0.01);
  EXPECT_FALSE(scenario.run.dt_s.has_value());
  EXPECT_DOUBLE_EQ(scenario.run.snapshot_every_s, 0.5e-6);
  EXPECT_EQ(scenario.run.energy_every_s, 0.0);
  EXPECT_EQ(scenario.run.threads, 0);
  EXPECT_EQ(scenario.output.dir, std::filesystem::path("/base/runs/test"));
}

TEST(ScenarioLoader, PlainNumbersAreSi) {
  std::string text = replaced(kExampleScenario, "\"6.7 km/s\"", "6700");
  text = replaced(text, "\"9.53 mm\"", "0.00953");
  text = replaced(text, "obliquity = \"0 deg\"", "obliquity = 0.5");
  const Scenario scenario = load(text);
  EXPECT_EQ(scenario.projectile.speed_m_per_s, 6700.0);
  EXPECT_EQ(scenario.projectile.diameter_m, 0.00953);
  EXPECT_EQ(scenario.projectile.obliquity_rad, 0.5);
}

TEST(ScenarioLoader, AnglesAndSecondPlate) {
  std::string text = replaced(kExampleScenario, "obliquity = \"0 deg\"", "obliquity = \"45 deg\"");
  text = replaced(text, "pitch = \"0 deg\"", "pitch = \"-30 deg\"");
  text = replaced(text, "\n[model]", R"(
[[plate]]
thickness = "3 mm"
width = "60 mm"
material = "Al2024-T3"
gap = "100 mm"
edge = "clamped"

[model])");
  const Scenario scenario = load(text);
  EXPECT_DOUBLE_EQ(scenario.projectile.obliquity_rad, 45 * kDegree);
  EXPECT_DOUBLE_EQ(scenario.projectile.pitch_rad, -30 * kDegree);
  ASSERT_EQ(scenario.plates.size(), 2u);
  EXPECT_DOUBLE_EQ(scenario.plates[1].gap_m, 0.1);
  EXPECT_EQ(scenario.plates[1].edge, PlateEdge::clamped);
}

TEST(ScenarioLoader, CylinderAndCuboid) {
  const Scenario cylinder =
      load(replaced(replaced(kExampleScenario, "\"sphere\"", "\"cylinder\""), "diameter = \"9.53 mm\"",
                    "diameter = \"5 mm\"\nlength = \"12 mm\""));
  EXPECT_EQ(cylinder.projectile.shape, ProjectileShape::cylinder);
  EXPECT_DOUBLE_EQ(cylinder.projectile.diameter_m, 5e-3);
  EXPECT_DOUBLE_EQ(cylinder.projectile.length_m, 12e-3);

  const Scenario cuboid = load(replaced(replaced(kExampleScenario, "\"sphere\"", "\"cuboid\""),
                                        "diameter = \"9.53 mm\"", "size = [\"4 mm\", 0.005, \"6 mm\"]"));
  EXPECT_EQ(cuboid.projectile.shape, ProjectileShape::cuboid);
  EXPECT_DOUBLE_EQ(cuboid.projectile.size_m[0], 4e-3);
  EXPECT_DOUBLE_EQ(cuboid.projectile.size_m[1], 5e-3);
  EXPECT_DOUBLE_EQ(cuboid.projectile.size_m[2], 6e-3);
}

TEST(ScenarioLoader, ModelOverridesAndSigma) {
  const Scenario scenario = load(replaced(kExampleScenario, "spacing = \"0.2 mm\"", R"(sigma = "0.1 mm"
stiffness = "1e4 N/m"
epsilon = "2e-15 J"
failure_strain = 0.1
mass = "2e-11 kg"
skin_fraction = 0.5
dt_safety = 0.1
max_step_fraction = 0.02)"));
  EXPECT_DOUBLE_EQ(*scenario.model.sigma_m, 1e-4);
  EXPECT_DOUBLE_EQ(scenario.model.spacing_m, std::pow(2.0, 1.0 / 6.0) * 1e-4);
  EXPECT_DOUBLE_EQ(*scenario.model.stiffness_N_per_m, 1e4);
  EXPECT_DOUBLE_EQ(*scenario.model.epsilon_J, 2e-15);
  EXPECT_DOUBLE_EQ(*scenario.model.failure_strain, 0.1);
  EXPECT_DOUBLE_EQ(*scenario.model.mass_kg, 2e-11);
  EXPECT_EQ(scenario.model.skin_fraction, 0.5);
  EXPECT_EQ(scenario.model.dt_safety, 0.1);
  EXPECT_EQ(scenario.model.max_step_fraction, 0.02);
}

TEST(ScenarioLoader, ConsistentSpacingAndSigmaAreAccepted) {
  std::ostringstream sigma_m;
  sigma_m << std::setprecision(17) << 0.2e-3 / std::pow(2.0, 1.0 / 6.0);
  const std::string text =
      replaced(kExampleScenario, "spacing = \"0.2 mm\"", "spacing = \"0.2 mm\"\nsigma = " + sigma_m.str());
  EXPECT_DOUBLE_EQ(load(text).model.spacing_m, 0.2e-3);
}

TEST(ScenarioLoader, RunTimesAndThreads) {
  const Scenario scenario = load(
      replaced(kExampleScenario, "dt = \"auto\"", "dt = \"2 ns\"\nenergy_every = \"0.1 us\"\nthreads = 8"));
  EXPECT_DOUBLE_EQ(*scenario.run.dt_s, 2e-9);
  EXPECT_DOUBLE_EQ(scenario.run.energy_every_s, 1e-7);
  EXPECT_EQ(scenario.run.threads, 8);
}

TEST(ScenarioLoader, DerivedSectionIsIgnored) {
  const std::string text =
      std::string(kExampleScenario) + "\n[derived]\nparticle_mass = 1e-12\nanything = \"x\"\n";
  expect_same_scenario(load(text), load(kExampleScenario));
}

TEST(ScenarioLoader, WrongDimensionMessageHasFileLineColumnKeyValueAndExpectation) {
  const auto errors = load_errors(replaced(kExampleScenario, "\"6.7 km/s\"", "\"5 mm\""));
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_EQ(errors[0],
            "test.toml:5:9: projectile.speed = \"5 mm\": expected a speed (m/s, km/s), got a length");
}

TEST(ScenarioLoader, UnknownKeySuggestsAndListsAllowed) {
  const auto errors = load_errors(replaced(kExampleScenario, "speed =", "sped ="));
  EXPECT_TRUE(
      any_contains(errors,
                   "test.toml:5:1: unknown key 'projectile.sped'; did you mean 'speed'? allowed in "
                   "[projectile]: shape, diameter, length, size, material, material_file, speed, obliquity, "
                   "pitch"))
      << joined(errors);
  EXPECT_EQ(errors.size(), 1u) << "the misspelt key is not reported again as missing:\n" << joined(errors);
}

TEST(ScenarioLoader, MissingKeyMessage) {
  const auto errors = load_errors(replaced(kExampleScenario, "speed = \"6.7 km/s\"\n", ""));
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_EQ(errors[0],
            "test.toml: [projectile] is missing required key 'speed' (a speed, e.g. \"6.7 km/s\")");
}

TEST(ScenarioLoader, WrongTypes) {
  const auto bool_speed = load_errors(replaced(kExampleScenario, "\"6.7 km/s\"", "true"));
  EXPECT_TRUE(any_contains(bool_speed,
                           "projectile.speed = true: expected a speed (m/s, km/s) as a number in m/s or "
                           "a string with a unit, got a boolean"))
      << joined(bool_speed);
  const auto number_material = load_errors(replaced(kExampleScenario, "\"Al2017-T4\"", "2017"));
  EXPECT_TRUE(any_contains(number_material,
                           "test.toml:4:12: projectile.material = 2017: expected a material name "
                           "as a string, got an integer"))
      << joined(number_material);
}

TEST(ScenarioLoader, ImpossibleValuesSayTheAllowedRange) {
  const auto negative = load_errors(replaced(kExampleScenario, "\"9.53 mm\"", "\"-1 mm\""));
  EXPECT_TRUE(any_contains(negative, "projectile.diameter = \"-1 mm\": must be greater than 0"))
      << joined(negative);
  const auto fast = load_errors(replaced(kExampleScenario, "\"6.7 km/s\"", "\"101 km/s\""));
  EXPECT_TRUE(any_contains(fast, "must be greater than 0 and at most 100 km/s")) << joined(fast);
  const auto nan_speed = load_errors(replaced(kExampleScenario, "\"6.7 km/s\"", "nan"));
  EXPECT_TRUE(any_contains(nan_speed, "projectile.speed = nan: expected a finite number"))
      << joined(nan_speed);
  const auto skin = load_errors(replaced(kExampleScenario, "lattice = \"fcc\"", "skin_fraction = 0"));
  EXPECT_TRUE(any_contains(skin, "model.skin_fraction = 0: must be greater than 0 and at most 1"))
      << joined(skin);
}

TEST(ScenarioLoader, PlainAngleOutOfRangeHintsAtDegrees) {
  const auto errors = load_errors(replaced(kExampleScenario, "obliquity = \"0 deg\"", "obliquity = 30"));
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_EQ(errors[0],
            "test.toml:6:13: projectile.obliquity = 30: must be at least 0 deg and less than 90 deg (a "
            "plain number is in radians); write \"30 deg\" for degrees");
}

TEST(ScenarioLoader, UnknownMaterialListsKnownOnes) {
  const auto errors = load_errors(replaced(kExampleScenario, "\"Al6061-T6\"", "\"Al7075-T6\""));
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_NE(errors[0].find(
                "test.toml:12:12: plate[0].material = \"Al7075-T6\": unknown material; known: Al6061-T6"),
            std::string::npos)
      << errors[0];
}

TEST(ScenarioLoader, UnknownEnumListsAllowed) {
  const auto errors = load_errors(replaced(kExampleScenario, "\"free\"", "\"welded\""));
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_EQ(errors[0], "test.toml:14:8: plate[0].edge = \"welded\": must be one of \"free\", \"clamped\"");
}

TEST(ScenarioLoader, UnknownSectionSuggestsOne) {
  const auto errors = load_errors(replaced(kExampleScenario, "[model]", "[modle]"));
  EXPECT_TRUE(any_contains(errors, "test.toml:16:2: unknown section [modle]; did you mean [model]?"))
      << joined(errors);
  EXPECT_EQ(errors.size(), 1u) << joined(errors);
}

TEST(ScenarioLoader, AllErrorsAreReportedAtOnce) {
  std::string text = replaced(kExampleScenario, "\"6.7 km/s\"", "\"5 mm\"");
  text = replaced(text, "width =", "widht =");
  text = replaced(text, "\"fcc\"", "\"bcc\"");
  const auto errors = load_errors(text);
  ASSERT_EQ(errors.size(), 3u) << joined(errors);
  EXPECT_TRUE(any_contains(errors, "test.toml:5:9: projectile.speed")) << joined(errors);
  EXPECT_TRUE(any_contains(errors, "test.toml:11:1: unknown key 'plate[0].widht'; did you mean 'width'?"))
      << joined(errors);
  EXPECT_TRUE(any_contains(errors, "test.toml:18:11: model.lattice = \"bcc\"")) << joined(errors);
}

TEST(ScenarioLoader, ThreeMistakesGiveThreeMessages) {
  std::string text = replaced(kExampleScenario, "\"6.7 km/s\"", "\"5 mm\"");
  text = replaced(text, "\"2.0 mm\"", "\"-2 mm\"");
  text = replaced(text, "\"10 us\"", "\"fast\"");
  const auto errors = load_errors(text);
  EXPECT_EQ(errors.size(), 3u) << joined(errors);
}

TEST(ScenarioLoader, WhatJoinsAllMessages) {
  try {
    load_scenario_string("", "empty.toml");
    FAIL() << "loaded an empty scenario";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.messages.size(), 4u);
    EXPECT_EQ(std::string(error.what()), joined(error.messages).substr(0, joined(error.messages).size() - 1));
  }
}

TEST(ScenarioLoader, CrossChecks) {
  const auto narrow = load_errors(replaced(kExampleScenario, "\"40 mm\"", "\"9 mm\""));
  ASSERT_EQ(narrow.size(), 1u) << joined(narrow);
  EXPECT_EQ(narrow[0],
            "test.toml:11:9: plate[0].width = \"9 mm\": the plate must be wider than the projectile, "
            "which is 0.00953 m across");
  const auto coarse = load_errors(replaced(kExampleScenario, "\"0.2 mm\"", "\"2.5 mm\""));
  ASSERT_EQ(coarse.size(), 1u) << joined(coarse);
  EXPECT_NE(
      coarse[0].find("test.toml:17:11: model.spacing = \"2.5 mm\": the particle spacing (0.0025 m) must be "
                     "smaller than the thickness of plate[0] (0.002 m)"),
      std::string::npos)
      << coarse[0];
}

TEST(ScenarioLoader, SyntaxErrorHasPosition) {
  const auto errors = load_errors(replaced(kExampleScenario, "\"6.7 km/s\"", "\"6.7 km/s"));
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_TRUE(errors[0].starts_with("test.toml:5:")) << errors[0];
  EXPECT_NE(errors[0].find("TOML syntax error"), std::string::npos) << errors[0];
}

TEST(ScenarioLoader, ResolvedRoundTrip) {
  const std::string cuboid = replaced(replaced(kExampleScenario, "\"sphere\"", "\"cuboid\""),
                                      "diameter = \"9.53 mm\"", "size = [\"4 mm\", \"5 mm\", \"6.1 mm\"]");
  const std::string everything =
      replaced(replaced(cuboid, "dt = \"auto\"", "dt = \"1.7 ns\"\nthreads = 3\nenergy_every = \"0.3 us\""),
               "lattice = \"fcc\"",
               "lattice = \"hcp\"\nstiffness = \"3.3e4 N/m\"\nepsilon = \"1e-16 J\"\nfailure_strain = 0.13\n"
               "mass = \"1e-11 kg\"\nskin_fraction = 0.4\ndt_safety = 0.07\nmax_step_fraction = 0.003");
  const std::string cylinder_with_sigma =
      replaced(replaced(replaced(kExampleScenario, "\"sphere\"", "\"cylinder\""), "diameter = \"9.53 mm\"",
                        "diameter = \"3.3 mm\"\nlength = \"7.1 mm\""),
               "spacing = \"0.2 mm\"", "sigma = \"0.1 mm\"");
  const std::string angled =
      replaced(replaced(kExampleScenario, "obliquity = \"0 deg\"", "obliquity = \"37 deg\""),
               "pitch = \"0 deg\"", "pitch = \"-12.5 deg\"");
  for (const std::string& text : {std::string(kExampleScenario), everything, cylinder_with_sigma, angled}) {
    const Scenario original = load(text);
    const std::string resolved = resolved_scenario_toml(original);
    SCOPED_TRACE(resolved);
    expect_same_scenario(load_scenario_string(resolved, "resolved.toml"), original);
  }
}

// Each parameter source is read, written into the resolved scenario by its name, and read back.
TEST(ScenarioLoader, ParameterSourceIsReadAndWrittenBack) {
  for (const ParameterSource source :
       {ParameterSource::automatic, ParameterSource::derived, ParameterSource::calibrated}) {
    const std::string name = parameter_source_name(source);
    const Scenario original = load(replaced(kExampleScenario, "spacing = \"0.2 mm\"",
                                            "spacing = \"0.2 mm\"\nparameters = \"" + name + "\""));
    EXPECT_EQ(original.model.parameters, source) << name;
    const std::string resolved = resolved_scenario_toml(original);
    EXPECT_NE(resolved.find("parameters = \"" + name + "\""), std::string::npos) << resolved;
    EXPECT_EQ(load_scenario_string(resolved, "resolved.toml").model.parameters, source) << name;
  }
}

TEST(ScenarioLoader, ResolvedHasSiValuesAndUnitComments) {
  const std::string resolved = resolved_scenario_toml(load(kExampleScenario));
  EXPECT_NE(resolved.find("diameter = 0.00953  # m\n"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("speed = 6700.0  # m/s\n"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("end_time = 1e-05  # s\n"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("dt = \"auto\""), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("dir = \"/base/runs/sphere_on_plate\""), std::string::npos) << resolved;
  EXPECT_EQ(resolved.find("stiffness"), std::string::npos) << "unset overrides are left out\n" << resolved;
}

TEST(ScenarioLoader, FileRelativeOutputDirAndSourceFile) {
  const auto folder = std::filesystem::temp_directory_path() / "hvisim_scenario_test";
  std::filesystem::create_directories(folder);
  const auto file = folder / "impact.toml";
  std::ofstream(file) << replaced(kExampleScenario, "dir = \"runs/sphere_on_plate\"\n", "");
  const Scenario scenario = load_scenario_file(file);
  EXPECT_EQ(scenario.source_file, file);
  EXPECT_EQ(scenario.output.dir, folder / "runs" / "impact");
  EXPECT_NE(resolved_scenario_toml(scenario).find("# Read from " + file.string()), std::string::npos);
}

TEST(ScenarioLoader, AbsoluteOutputDirIsKept) {
  const Scenario scenario = load(replaced(kExampleScenario, "\"runs/sphere_on_plate\"", "\"/data/out\""));
  EXPECT_EQ(scenario.output.dir, std::filesystem::path("/data/out"));
}

// Every scenario shipped in examples/ (and examples/whipple/) loads; the studies in
// examples/studies/ are study files, tested by the study tests.
TEST(ScenarioLoader, EveryShippedExampleScenarioLoads) {
  const std::filesystem::path examples = std::filesystem::path(HVISIM_SOURCE_DIR) / "examples";
  int loaded = 0;
  for (const auto& folder : {examples, examples / "whipple"})
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
      if (entry.path().extension() != ".toml") continue;
      EXPECT_NO_THROW(load_scenario_file(entry.path())) << entry.path();
      ++loaded;
    }
  EXPECT_GE(loaded, 5);
}

}  // namespace
}  // namespace hvisim
