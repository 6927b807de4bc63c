// A development Whipple test as a scenario: the text loads, and the plates, gap, materials,
// speed, spacing and end time follow the stated rules.
#include "validation/whipple_scenario.hpp"

#include "empirical/whipple_tests.hpp"
#include "geometry/lattice_sphere.hpp"
#include "scenario/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

namespace hvisim::validation {
namespace {

std::vector<empirical::WhippleTest> tests() {
  return empirical::read_whipple_tests(std::filesystem::path(HVISIM_SOURCE_DIR) / "data" / "validation" /
                                       "whipple_dev_tests.csv");
}

const empirical::WhippleTest& row(const std::vector<empirical::WhippleTest>& all, int number) {
  for (const auto& t : all)
    if (t.row == number) return t;
  throw std::runtime_error("no row " + std::to_string(number));
}

Scenario load(const SphereScenario& s) { return load_scenario_string(scenario_toml(s), "whipple.toml"); }

// The spacing of the rules: the largest at or below r0_rule where the lattice sphere has its
// nominal mass to 1 %.
double matched(double diameter_m, double r0_rule_m) {
  return mass_matched_sphere_spacing_m(LatticeType::fcc, diameter_m, r0_rule_m);
}

TEST(WhippleScenario, Swift2068MapsToABumperGapAndRearWall) {
  const auto all = tests();
  const auto& t =
      row(all, 192);  // shot 2068: 3.18 mm 2017-T4 at 7.27 km/s, 1.6 mm / 50.8 mm / 1.27 mm 6061-T6
  const Scenario s = load(whipple_scenario(t, kFullWhippleRules));
  EXPECT_EQ(s.projectile.material, "Al2017-T4");
  EXPECT_DOUBLE_EQ(s.projectile.diameter_m, 3.18e-3);
  EXPECT_DOUBLE_EQ(s.projectile.speed_m_per_s, 7270.0);
  EXPECT_EQ(s.projectile.obliquity_rad, 0.0);
  ASSERT_EQ(s.plates.size(), 2u);
  EXPECT_EQ(s.plates[0].material, "Al6061-T6");
  EXPECT_EQ(s.plates[1].material, "Al6061-T6");
  EXPECT_NEAR(s.plates[0].thickness_m, 1.6e-3, 1e-12);
  EXPECT_NEAR(s.plates[1].thickness_m, 1.27e-3, 1e-12);
  EXPECT_NEAR(s.plates[1].gap_m, 50.8e-3, 1e-12);
  EXPECT_NEAR(s.plates[0].width_m, 6 * 3.18e-3, 1e-12);
  const double footprint = 2 * (50.8e-3 * std::tan(std::numbers::pi / 6) + 2 * 3.18e-3);  // 71.4 mm < 25 d
  EXPECT_NEAR(s.plates[1].width_m, footprint, 1e-9);
  EXPECT_NEAR(s.run.end_time_s, 50.8e-3 / (0.4 * 7270) + 5e-6, 1e-12);
  // d / 10 (the plates are thick enough) is 3.6 % heavy; the spacing that matches the mass is 1 % finer.
  EXPECT_DOUBLE_EQ(s.model.spacing_m, matched(3.18e-3, 0.318e-3));
  EXPECT_LT(s.model.spacing_m, 0.318e-3);
  EXPECT_GT(s.model.spacing_m, 0.318e-3 / 1.02);
  EXPECT_NEAR(lattice_sphere_mass_ratio(LatticeType::fcc, s.model.spacing_m, 3.18e-3), 1.0, 0.01);
  EXPECT_EQ(s.model.parameters, ParameterSource::automatic);  // the default model
  EXPECT_EQ(s.model.bond, BondModel::brittle);
}

// The validation cases write every parameter source with each bond model (cranfield: the
// calibrated sets with ductile and deviatoric bonds next to the default and the derived model).
TEST(ScenarioText, WritesEveryBondModelAndEveryParameterSource) {
  const auto all = tests();
  for (const ParameterSource source :
       {ParameterSource::automatic, ParameterSource::derived, ParameterSource::calibrated})
    for (const BondModel bond : {BondModel::brittle, BondModel::ductile, BondModel::deviatoric}) {
      SphereScenario text = whipple_scenario(row(all, 192), kFullWhippleRules);
      text.bond = bond;
      text.parameters = source;
      const Scenario s = load(text);
      EXPECT_EQ(s.model.bond, bond) << bond_model_name(bond);
      EXPECT_EQ(s.model.parameters, source) << parameter_source_name(source);
    }
}

TEST(WhippleScenario, QuickRulesAreCoarserAndCapTheWallAtTenDiameters) {
  const auto all = tests();
  const Scenario s = load(whipple_scenario(row(all, 192), kQuickWhippleRules));
  EXPECT_NEAR(s.plates[1].width_m, 10 * 3.18e-3, 1e-12);
  EXPECT_DOUBLE_EQ(s.model.spacing_m, matched(3.18e-3, 3.18e-3 / 4.5));  // 4.5 across is 17 % heavy
  EXPECT_NEAR(lattice_sphere_mass_ratio(LatticeType::fcc, s.model.spacing_m, 3.18e-3), 1.0, 0.01);
  EXPECT_GE(fcc_layers(s.plates[1].thickness_m, s.model.spacing_m), 3);
}

TEST(WhippleScenario, PureAluminiumIsAl1100AndThinPlatesSetTheSpacing) {
  const auto all = tests();
  const auto& t = row(all, 30);  // Lundeberg shot 83: AA99.9% sphere on 0.51 mm AA2024-T3 plates, S 63.5 mm
  const SphereScenario text = whipple_scenario(t, kFullWhippleRules);
  const Scenario s = load(text);
  EXPECT_EQ(s.projectile.material, "Al1100-O");
  EXPECT_EQ(s.plates[0].material, "Al2024-T3");
  EXPECT_EQ(s.plates[1].material, "Al2024-T3");
  EXPECT_DOUBLE_EQ(s.model.spacing_m, matched(3.18e-3, 0.51e-3 * std::numbers::sqrt2 / 3));
  EXPECT_EQ(fcc_layers(s.plates[0].thickness_m, s.model.spacing_m), 3);
  EXPECT_NE(scenario_toml(text).find("Al1100-O, the closest built-in"), std::string::npos);
  // A long standoff: the wall's footprint is capped at 25 d.
  const Scenario far = load(whipple_scenario(row(all, 38), kFullWhippleRules));  // S = 177.8 mm
  EXPECT_NEAR(far.plates[1].width_m, 25 * 3.18e-3, 1e-12);
}

TEST(WhippleScenario, CoarseRulesResolveSixParticlesAcrossAndTwoLayers) {
  const auto all = tests();
  const Scenario s = load(whipple_scenario(row(all, 192), kCoarseWhippleRules));
  EXPECT_DOUBLE_EQ(s.model.spacing_m,
                   matched(3.18e-3, 3.18e-3 / 6));  // the plates (1.6, 1.27 mm) are thick enough
  EXPECT_NEAR(s.plates[1].width_m, 2 * (50.8e-3 * std::tan(std::numbers::pi / 6) + 2 * 3.18e-3), 1e-9);
  const Scenario thin = load(whipple_scenario(row(all, 30), kCoarseWhippleRules));  // 0.51 mm plates
  EXPECT_DOUBLE_EQ(thin.model.spacing_m, matched(3.18e-3, 0.51e-3 * std::numbers::sqrt2 / 2));
  EXPECT_EQ(fcc_layers(thin.plates[0].thickness_m, thin.model.spacing_m), 2);
}

TEST(WhippleScenario, EveryTestOfTheTableLoadsInEverySet) {
  struct Set {
    WhippleRules rules;
    int min_layers;
    double particles_across;
  };
  for (const auto& t : tests())
    for (const Set& set : {Set{kFullWhippleRules, 3, 10.0}, Set{kCoarseWhippleRules, 2, 6.0},
                           Set{kQuickWhippleRules, 2, 4.5}}) {
      const Scenario s = load(whipple_scenario(t, set.rules));
      EXPECT_EQ(s.plates.size(), 2u) << "row " << t.row;
      EXPECT_GE(fcc_layers(std::min(s.plates[0].thickness_m, s.plates[1].thickness_m), s.model.spacing_m),
                set.min_layers)
          << "row " << t.row;
      EXPECT_LE(s.model.spacing_m, t.projectile_diameter_m / set.particles_across + 1e-15) << "row " << t.row;
      EXPECT_NEAR(lattice_sphere_mass_ratio(LatticeType::fcc, s.model.spacing_m, t.projectile_diameter_m),
                  1.0, 0.01)
          << "row " << t.row;
    }
}

TEST(WhippleScenario, SpacingsAreFoundByNameAndAnUnknownNameListsTheAllowedOnes) {
  EXPECT_DOUBLE_EQ(whipple_spacing_named("full").rules.particles_across, 10.0);
  EXPECT_DOUBLE_EQ(whipple_spacing_named("coarse").rules.particles_across, 6.0);
  const WhippleRules rough = whipple_spacing_named("rough").rules;  // the quick set's rules, for all tests
  EXPECT_DOUBLE_EQ(rough.particles_across, kQuickWhippleRules.particles_across);
  EXPECT_DOUBLE_EQ(rough.layer_spacings, kQuickWhippleRules.layer_spacings);
  EXPECT_DOUBLE_EQ(rough.wall_cap_over_d, kQuickWhippleRules.wall_cap_over_d);
  EXPECT_EQ(whipple_spacing_names(), "full, coarse, rough");
  try {
    whipple_spacing_named("medium");
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'medium' (allowed: full, coarse, rough)"), std::string::npos)
        << e.what();
  }
}

TEST(WhippleScenario, MaterialsWithoutABuiltInAreRefused) {
  EXPECT_EQ(builtin_material_for("AA6061-T6"), "Al6061-T6");
  EXPECT_EQ(builtin_material_for("AA99.9%"), "Al1100-O");
  EXPECT_THROW(builtin_material_for("Ti-6Al-4V"), std::invalid_argument);
}

}  // namespace
}  // namespace hvisim::validation
