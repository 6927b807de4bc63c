// A user's own materials: [[material]] tables, material files, lookups, errors and the resolved round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "materials/model_parameters.hpp"
#include "materials/spall_strength.hpp"
#include "scenario/material_section.hpp"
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

// Ti-6Al-4V: Hugoniot of Marsh (LASL Shock Hugoniot Data, 1980), handbook moduli and strength.
constexpr std::string_view kTitanium = R"(
[[material]]
name = "Ti6Al4V"
density = "4430 kg/m^3"
youngs_modulus = "113.8 GPa"
shear_modulus = "44 GPa"
yield_strength = "880 MPa"
bulk_sound_speed = "5.13 km/s"
hugoniot_slope = 1.028
gruneisen_gamma0 = 1.23
tensile_strength = "950 MPa"
elongation_at_break = 0.14
sources = "Marsh1980; MatWeb"
)";

std::string with_titanium_projectile(std::string_view material_table = kTitanium) {
  return replaced(kExampleScenario, "material = \"Al2017-T4\"", "material = \"ti 6al4v\"") +
         std::string(material_table);
}

std::filesystem::path fresh_folder(const std::string& name) {
  const auto folder = std::filesystem::temp_directory_path() / ("hvisim_material_test_" + name);
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

void write(const std::filesystem::path& file, std::string_view text) { std::ofstream(file) << text; }

// kTitanium as a material file: [material] in place of [[material]].
std::string titanium_file_text() { return replaced(kTitanium, "[[material]]", "[material]"); }

TEST(UserMaterial, TableIsReadInSiAndNamedByBodies) {
  const Scenario scenario = load_scenario_string(with_titanium_projectile(), "test.toml");
  ASSERT_EQ(scenario.materials.size(), 1u);
  const MaterialProperties& m = scenario.materials[0].properties;
  EXPECT_EQ(scenario.projectile.material, "Ti6Al4V");  // the canonical name, matched like built-in names
  EXPECT_EQ(scenario.plates[0].material, "Al6061-T6");
  EXPECT_EQ(m.density_kg_per_m3, 4430.0);
  EXPECT_DOUBLE_EQ(m.youngs_modulus_Pa, 113.8e9);
  EXPECT_DOUBLE_EQ(m.shear_modulus_Pa, 44e9);
  EXPECT_DOUBLE_EQ(m.yield_strength_Pa, 880e6);
  EXPECT_DOUBLE_EQ(m.bulk_sound_speed_m_per_s, 5130.0);
  EXPECT_EQ(m.hugoniot_slope_s, 1.028);
  EXPECT_EQ(m.gruneisen_gamma0, 1.23);
  EXPECT_DOUBLE_EQ(*m.ultimate_tensile_strength_Pa, 950e6);
  EXPECT_EQ(m.elongation_at_break, 0.14);
  EXPECT_EQ(m.sources, "Marsh1980; MatWeb");
  EXPECT_FALSE(scenario.materials[0].calibrated);
  EXPECT_EQ(find_material("TI6AL4V", scenario.materials), &m);
  EXPECT_NE(find_material("Al6061-T6", scenario.materials), nullptr);  // built-ins still found
}

TEST(UserMaterial, SoundSpeedFromTheModuliWhenNotGiven) {
  const Scenario scenario = load_scenario_string(
      with_titanium_projectile(replaced(kTitanium, "bulk_sound_speed = \"5.13 km/s\"\n", "")), "test.toml");
  // K = E G / (3 (3 G - E)) = 113.8 * 44 / (3 * 18.2) GPa = 91.7 GPa; c = sqrt(K / rho) = 4550 m/s.
  const double K = 113.8e9 * 44e9 / (3 * (3 * 44e9 - 113.8e9));
  EXPECT_NEAR(scenario.materials[0].properties.bulk_sound_speed_m_per_s, std::sqrt(K / 4430.0), 1e-9);
  EXPECT_NEAR(scenario.materials[0].properties.bulk_sound_speed_m_per_s, 4550.0, 5.0);
  EXPECT_EQ(scenario.materials[0].properties.bulk_sound_speed_origin, "from E and G");
}

TEST(UserMaterial, ResolvedScenarioIsSelfContained) {
  const std::string calibrated = std::string(kTitanium) +
                                 "[material.calibrated]\nstiffness_factor = 0.71\nmie_n = 9\nmie_m = 4.5\n"
                                 "failure_strain_factor = 1.2\nprovenance = \"by hand\"\n";
  const std::string from_moduli = replaced(kTitanium, "bulk_sound_speed = \"5.13 km/s\"\n", "");
  const std::string second =
      replaced(replaced(from_moduli, "Ti6Al4V", "Ti-B"), "sources = \"Marsh1980; MatWeb\"\n", "");
  for (const std::string& text :
       {with_titanium_projectile(calibrated),
        with_titanium_projectile(from_moduli + replaced(second, "tensile_strength = \"950 MPa\"\n", ""))}) {
    const Scenario original = load_scenario_string(text, "test.toml", {}, "/base");
    const std::string resolved = resolved_scenario_toml(original);
    SCOPED_TRACE(resolved);
    EXPECT_NE(resolved.find("[[material]]"), std::string::npos);
    EXPECT_NE(resolved.find("density = 4430.0  # kg/m3"), std::string::npos);
    const Scenario again = load_scenario_string(resolved, "resolved.toml");
    expect_same_scenario(again, original);
    EXPECT_EQ(again.materials, original.materials);
  }
}

TEST(UserMaterial, AMeasuredSpallStrengthWinsOverGradysAndTravelsInTheResolvedScenario) {
  // A test value, not a measurement of the alloy.
  const std::string measured = replaced(kTitanium, "elongation_at_break = 0.14\n",
                                        "elongation_at_break = 0.14\nspall_strength = \"3.5 GPa\"\n");
  const Scenario scenario = load_scenario_string(with_titanium_projectile(measured), "test.toml");
  const MaterialProperties& m = scenario.materials[0].properties;
  ASSERT_TRUE(m.spall_strength_Pa);
  EXPECT_DOUBLE_EQ(*m.spall_strength_Pa, 3.5e9);
  EXPECT_EQ(spall_strength_Pa(m), 3.5e9);
  EXPECT_STREQ(spall_strength_origin(m), "measured");
  const std::string resolved = resolved_scenario_toml(scenario);
  EXPECT_NE(resolved.find("spall_strength = 3500000000.0"), std::string::npos) << resolved;
  EXPECT_EQ(load_scenario_string(resolved, "resolved.toml").materials, scenario.materials);
  // Without it, Grady's energy limit from the table's own properties.
  const Scenario without = load_scenario_string(with_titanium_projectile(), "test.toml");
  const MaterialProperties& plain = without.materials[0].properties;
  EXPECT_FALSE(plain.spall_strength_Pa);
  EXPECT_EQ(spall_strength_Pa(plain), grady_spall_strength_Pa(plain));
  const auto errors = load_errors(with_titanium_projectile(replaced(measured, "\"3.5 GPa\"", "\"-1 GPa\"")));
  EXPECT_TRUE(any_contains(errors, "material[0].spall_strength")) << joined(errors);
}

TEST(UserMaterial, MaterialFileIsReadRelativeToTheScenario) {
  const auto folder = fresh_folder("relative");
  std::filesystem::create_directories(folder / "materials");
  write(folder / "materials" / "ti.toml", titanium_file_text());
  const std::string text = replaced(
      replaced(kExampleScenario, "material = \"Al2017-T4\"", "material_file = \"materials/ti.toml\""),
      "material = \"Al6061-T6\"", "material_file = \"materials/ti.toml\"");
  write(folder / "scenario.toml", text);
  const Scenario scenario = load_scenario_file(folder / "scenario.toml");
  ASSERT_EQ(scenario.materials.size(), 1u) << "the same file twice is one material";
  EXPECT_EQ(scenario.projectile.material, "Ti6Al4V");
  EXPECT_EQ(scenario.plates[0].material, "Ti6Al4V");
  EXPECT_EQ(scenario.materials[0].properties.density_kg_per_m3, 4430.0);
  // The resolved scenario holds the material itself, so a run folder needs no other file.
  const Scenario again = load_scenario_string(resolved_scenario_toml(scenario), "elsewhere.toml");
  EXPECT_EQ(again.materials, scenario.materials);
}

TEST(UserMaterial, MaterialFileWrittenAndReadBack) {
  const auto folder = fresh_folder("write");
  UserMaterial material = load_scenario_string(with_titanium_projectile(), "test.toml").materials[0];
  material.calibrated = CalibratedSet{
      "Ti6Al4V", LatticeType::hcp, 0.66, 10, 5, 1.1, 0.8, -0.004, "hvisim calibrate --material-file x"};
  write(folder / "Ti6Al4V.material.toml", material_file_toml(material, "Ti6Al4V with its calibrated set"));
  EXPECT_EQ(load_material_file(folder / "Ti6Al4V.material.toml"), material);
}

TEST(UserMaterial, CalibratedSetOfAUserMaterialScalesTheModel) {
  const std::string text = with_titanium_projectile(
      std::string(kTitanium) + "[material.calibrated]\nstiffness_factor = 0.5\nmie_n = 10\nmie_m = 5\n");
  const Scenario scenario = load_scenario_string(text, "test.toml");
  ModelSpec spec = scenario.model;
  spec.parameters = ParameterSource::derived;
  const MaterialProperties& ti = scenario.materials[0].properties;
  const ParticleModel derived = derive_particle_model(ti, spec, scenario.materials);
  spec.parameters = ParameterSource::calibrated;
  const ParticleModel calibrated = derive_particle_model(ti, spec, scenario.materials);
  EXPECT_DOUBLE_EQ(calibrated.stiffness_N_per_m, 0.5 * derived.stiffness_N_per_m);
  EXPECT_EQ(calibrated.mie_n, 10.0);
  EXPECT_EQ(calibrated.mie_m, 5.0);
  spec.lattice = LatticeType::hcp;  // the set is for fcc
  try {
    derive_particle_model(ti, spec, scenario.materials);
    ADD_FAILURE() << "an fcc set was used on hcp";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("is for the other lattice"), std::string::npos) << e.what();
  }
}

// The default, parameters = "auto": a user material without [material.calibrated] is
// derived, the built-in plate beside it takes its shipped set; with the table, its own.
TEST(UserMaterial, AutoDerivesAUserMaterialWithoutASetAndCalibratesTheBuiltInBesideIt) {
  const Scenario plain = load_scenario_string(with_titanium_projectile(), "test.toml");
  ASSERT_EQ(plain.model.parameters, ParameterSource::automatic);
  const MaterialProperties& ti = plain.materials[0].properties;
  EXPECT_FALSE(derive_particle_model(ti, plain.model, plain.materials).from_calibrated_set);
  const MaterialProperties& plate = *find_material(plain.plates[0].material);
  EXPECT_TRUE(derive_particle_model(plate, plain.model, plain.materials).from_calibrated_set);

  const Scenario with_set = load_scenario_string(
      with_titanium_projectile(std::string(kTitanium) + "[material.calibrated]\nstiffness_factor = 0.5\n"),
      "test.toml");
  ModelSpec derived = with_set.model;
  derived.parameters = ParameterSource::derived;
  const ParticleModel own = derive_particle_model(ti, with_set.model, with_set.materials);
  EXPECT_TRUE(own.from_calibrated_set);
  EXPECT_DOUBLE_EQ(own.stiffness_N_per_m,
                   0.5 * derive_particle_model(ti, derived, with_set.materials).stiffness_N_per_m);
}

// A set's deviatoric factors go to the deviatoric bond only; the ductile bond keeps its own.
TEST(UserMaterial, DeviatoricFactorsOfACalibratedSetGoToTheDeviatoricBond) {
  const std::string text =
      with_titanium_projectile(std::string(kTitanium) +
                               "[material.calibrated]\nstiffness_factor = 0.5\nfailure_strain_factor = 1.2\n"
                               "deviatoric_failure_strain_factor = 0.7\ndeviatoric_hardening = -0.003\n");
  const Scenario scenario = load_scenario_string(text, "test.toml");
  ModelSpec spec = scenario.model;
  spec.parameters = ParameterSource::calibrated;
  const MaterialProperties& ti = scenario.materials[0].properties;
  spec.bond = BondModel::deviatoric;
  const ParticleModel deviatoric = derive_particle_model(ti, spec, scenario.materials);
  EXPECT_DOUBLE_EQ(deviatoric.failure_strain, 0.7 * 0.14);
  EXPECT_EQ(deviatoric.hardening, -0.003);
  spec.bond = BondModel::ductile;
  const ParticleModel ductile = derive_particle_model(ti, spec, scenario.materials);
  EXPECT_DOUBLE_EQ(ductile.failure_strain, 1.2 * 0.14);
  EXPECT_GT(ductile.hardening, 0.0);
  spec.hardening = 0.01;  // a [model] value wins over the set's
  spec.bond = BondModel::deviatoric;
  EXPECT_EQ(derive_particle_model(ti, spec, scenario.materials).hardening, 0.01);
  const auto errors = load_errors(with_titanium_projectile(
      std::string(kTitanium) +
      "[material.calibrated]\nstiffness_factor = 0.5\ndeviatoric_failure_strain_factor = 0.7\n"));
  EXPECT_TRUE(any_contains(errors, "comes with deviatoric_hardening")) << joined(errors);
}

TEST(UserMaterial, BadTablesGiveNamedErrors) {
  struct Case {
    std::string edit_from, edit_to, expected;
  };
  const Case cases[] = {
      {"name = \"Ti6Al4V\"", "name = \"AA 6061-T6\"", "is the name of the built-in material Al6061-T6"},
      {"density = \"4430 kg/m^3\"\n", "", "[material[0]] is missing required key 'density'"},
      {"density", "densty", "did you mean 'density'?"},
      {"\"44 GPa\"\nyield_strength = \"880 MPa\"\nbulk_sound_speed = \"5.13 km/s\"",
       "\"30 GPa\"\nyield_strength = \"880 MPa\"", "3 G must exceed E"},
      {"\"880 MPa\"", "\"880 m/s\"", "material[0].yield_strength"},
      {"\"950 MPa\"", "\"500 MPa\"", "is below the yield strength"},
      {"name = \"Ti6Al4V\"", "name = \"--\"", "must contain a letter or a digit"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.expected);
    const auto errors = load_errors(with_titanium_projectile(replaced(kTitanium, c.edit_from, c.edit_to)));
    EXPECT_TRUE(any_contains(errors, c.expected)) << joined(errors);
  }
  const auto twice = load_errors(with_titanium_projectile(std::string(kTitanium) + std::string(kTitanium)));
  EXPECT_TRUE(any_contains(
      twice, "test.toml:42:8: material[1].name = \"Ti6Al4V\": material 'Ti6Al4V' is defined twice"))
      << joined(twice);
  const auto bad_set = load_errors(with_titanium_projectile(
      std::string(kTitanium) + "[material.calibrated]\nstiffness_factor = 0.5\nmie_n = 5\nmie_m = 6\n"));
  EXPECT_TRUE(any_contains(bad_set, "material[0].calibrated.mie_m = 6: must be below mie_n"))
      << joined(bad_set);
  const auto unknown = load_errors(replaced(kExampleScenario, "\"Al2017-T4\"", "\"Ti6Al4V\""));
  EXPECT_TRUE(any_contains(unknown, "or define it in a [[material]] table, or give material_file"))
      << joined(unknown);
}

TEST(UserMaterial, BadMaterialFilesGiveNamedErrors) {
  const auto folder = fresh_folder("bad_files");
  const auto scenario_with = [&](std::string_view body_keys) {
    return replaced(kExampleScenario, "material = \"Al2017-T4\"", body_keys);
  };
  const auto errors_of = [&](std::string_view text) {
    write(folder / "scenario.toml", text);
    try {
      load_scenario_file(folder / "scenario.toml");
    } catch (const ScenarioError& e) {
      return e.messages;
    }
    ADD_FAILURE() << "loaded:\n" << text;
    return std::vector<std::string>{};
  };
  const std::string scenario_name = (folder / "scenario.toml").string();

  auto errors = errors_of(scenario_with("material_file = \"none.toml\""));
  EXPECT_TRUE(any_contains(errors, scenario_name + ":4:17: projectile.material_file = \"none.toml\": " +
                                       (folder / "none.toml").string() + ": material file not found"))
      << joined(errors);

  write(folder / "bad.toml", replaced(titanium_file_text(), "\"113.8 GPa\"", "\"113.8\""));
  errors = errors_of(scenario_with("material_file = \"bad.toml\""));
  EXPECT_TRUE(any_contains(errors, (folder / "bad.toml").string() + ":5:18: material.youngs_modulus"))
      << joined(errors);

  write(folder / "two.toml", titanium_file_text() + "[model]\nspacing = 1\n");
  errors = errors_of(scenario_with("material_file = \"two.toml\""));
  EXPECT_TRUE(any_contains(errors, "a material file holds one [material] table")) << joined(errors);

  write(folder / "empty.toml", "# nothing\n");
  errors = errors_of(scenario_with("material_file = \"empty.toml\""));
  EXPECT_TRUE(any_contains(errors, "missing the [material] table")) << joined(errors);

  write(folder / "ti.toml", titanium_file_text());
  errors = errors_of(scenario_with("material = \"Al2017-T4\"\nmaterial_file = \"ti.toml\""));
  EXPECT_TRUE(any_contains(errors, "give either material or material_file, not both")) << joined(errors);

  write(folder / "other_ti.toml", replaced(titanium_file_text(), "\"880 MPa\"", "\"900 MPa\""));
  errors = errors_of(replaced(scenario_with("material_file = \"ti.toml\""), "material = \"Al6061-T6\"",
                              "material_file = \"other_ti.toml\""));
  EXPECT_TRUE(any_contains(errors, "defines material 'Ti6Al4V' again with other values")) << joined(errors);

  EXPECT_THROW(load_material_file(folder / "bad.toml"), ScenarioError);
}

}  // namespace
}  // namespace hvisim
