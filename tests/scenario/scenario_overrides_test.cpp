// --set overrides: paths, plate indices, value parsing, and their error messages.
#include <gtest/gtest.h>

#include "scenario/scenario_loader.hpp"
#include "scenario_test_support.hpp"

namespace hvisim {
namespace {

using testing_support::any_contains;
using testing_support::joined;
using testing_support::kExampleScenario;
using testing_support::load_errors;
using testing_support::replaced;

const std::string kTwoPlates = replaced(kExampleScenario, "\n[model]", R"(
[[plate]]
thickness = "3 mm"
width = "60 mm"
material = "Al6061-T6"
gap = "100 mm"

[model])");

Scenario load_with(const std::vector<std::string>& overrides, std::string_view text = kTwoPlates) {
  return load_scenario_string(text, "test.toml", overrides);
}

TEST(ScenarioOverrides, BareStringAndQuotedValues) {
  EXPECT_DOUBLE_EQ(load_with({"projectile.speed=5km/s"}).projectile.speed_m_per_s, 5000.0);
  EXPECT_DOUBLE_EQ(load_with({"projectile.speed=5 km/s"}).projectile.speed_m_per_s, 5000.0);
  EXPECT_DOUBLE_EQ(load_with({"projectile.speed=\"5 km/s\""}).projectile.speed_m_per_s, 5000.0);
  EXPECT_DOUBLE_EQ(load_with({"projectile.speed=4200"}).projectile.speed_m_per_s, 4200.0);
  EXPECT_EQ(load_with({"projectile.material=Al1100-O"}).projectile.material, "Al1100-O");
  EXPECT_EQ(load_with({"run.threads=4"}).run.threads, 4);
  EXPECT_DOUBLE_EQ(*load_with({"run.dt=1ns"}).run.dt_s, 1e-9);
}

TEST(ScenarioOverrides, BothPlateIndexSyntaxes) {
  EXPECT_DOUBLE_EQ(load_with({"plate.1.thickness=4mm"}).plates[1].thickness_m, 4e-3);
  EXPECT_DOUBLE_EQ(load_with({"plate[1].thickness=4mm"}).plates[1].thickness_m, 4e-3);
  const Scenario scenario = load_with({"plate[0].width=50 mm", "plate.1.edge=clamped"});
  EXPECT_DOUBLE_EQ(scenario.plates[0].width_m, 50e-3);
  EXPECT_EQ(scenario.plates[1].edge, PlateEdge::clamped);
}

TEST(ScenarioOverrides, CanAddKeysAndSectionsTheFileLacks) {
  const std::string cuboid =
      replaced(replaced(kTwoPlates, "\"sphere\"", "\"cuboid\""), "diameter = \"9.53 mm\"", "size = \"x\"");
  const Scenario scenario =
      load_with({"model.failure_strain=0.2", "projectile.size=[0.001, \"2 mm\", 3e-3]"}, cuboid);
  EXPECT_DOUBLE_EQ(*scenario.model.failure_strain, 0.2);
  EXPECT_EQ(scenario.projectile.size_m, (std::array<double, 3>{0.001, 0.002, 0.003}));
  const std::string without_output{kExampleScenario.substr(0, kExampleScenario.find("[output]"))};
  EXPECT_EQ(load_with({"output.dir=/tmp/x"}, without_output).output.dir, std::filesystem::path("/tmp/x"));
}

TEST(ScenarioOverrides, LaterOverridesWin) {
  EXPECT_DOUBLE_EQ(load_with({"projectile.speed=5km/s", "projectile.speed=6km/s"}).projectile.speed_m_per_s,
                   6000.0);
}

TEST(ScenarioOverrides, UnknownKeySuggests) {
  const auto errors = load_errors(kTwoPlates, {"projectile.sped=7km/s"});
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_TRUE(
      errors[0].starts_with("--set projectile.sped=7km/s: unknown key 'projectile.sped'; did you mean "
                            "'speed'? allowed in [projectile]: shape,"))
      << errors[0];
}

TEST(ScenarioOverrides, UnknownSectionSuggests) {
  const auto errors = load_errors(kTwoPlates, {"modle.spacing=1mm"});
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_TRUE(
      errors[0].starts_with("--set modle.spacing=1mm: unknown section 'modle'; did you mean 'model'?"))
      << errors[0];
}

TEST(ScenarioOverrides, BadPlatePaths) {
  const auto missing_plate = load_errors(kTwoPlates, {"plate.2.thickness=1mm"});
  EXPECT_TRUE(any_contains(missing_plate,
                           "--set plate.2.thickness=1mm: there is no plate 2: the file has 2 "
                           "[[plate]] tables (numbered from 0)"))
      << joined(missing_plate);
  const auto no_index = load_errors(kTwoPlates, {"plate.thickness=1mm"});
  EXPECT_TRUE(any_contains(no_index, "expected plate.N.key or plate[N].key")) << joined(no_index);
  const auto bad_index = load_errors(kTwoPlates, {"plate.first.thickness=1mm"});
  EXPECT_TRUE(any_contains(bad_index, "expected a plate number after 'plate'")) << joined(bad_index);
  const auto too_deep = load_errors(kTwoPlates, {"projectile.speed.x=1"});
  EXPECT_TRUE(any_contains(too_deep, "expected projectile.key")) << joined(too_deep);
  const auto no_equals = load_errors(kTwoPlates, {"projectile.speed"});
  EXPECT_TRUE(any_contains(no_equals, "--set projectile.speed: expected key.path=value"))
      << joined(no_equals);
  const auto derived = load_errors(kTwoPlates, {"derived.mass=1"});
  EXPECT_TRUE(any_contains(derived, "unknown section 'derived'")) << joined(derived);
}

TEST(ScenarioOverrides, InvalidValuesNameTheOverride) {
  const auto errors = load_errors(kTwoPlates, {"plate[1].gap=-5mm", "projectile.speed=5mm"});
  ASSERT_EQ(errors.size(), 2u) << joined(errors);
  EXPECT_TRUE(
      any_contains(errors, "--set projectile.speed=5mm: projectile.speed = \"5mm\": expected a speed"))
      << joined(errors);
  EXPECT_TRUE(any_contains(errors, "--set plate[1].gap=-5mm: plate[1].gap = \"-5mm\": must be at least 0"))
      << joined(errors);
  const auto element = load_errors(replaced(kTwoPlates, "\"sphere\"", "\"cuboid\""),
                                   {"projectile.size=[\"1 mm\", \"-1 mm\", \"1 mm\"]"});
  EXPECT_TRUE(any_contains(element,
                           "--set projectile.size=[\"1 mm\", \"-1 mm\", \"1 mm\"]: projectile.size[1] = "
                           "\"-1 mm\": must be greater than 0"))
      << joined(element);
}

TEST(ScenarioOverrides, OverridesAreCheckedLikeFileValues) {
  const auto errors = load_errors(kTwoPlates, {"plate.0.width=5mm"});
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_EQ(errors[0],
            "--set plate.0.width=5mm: plate[0].width = \"5mm\": the plate must be wider than the "
            "projectile, which is 0.00953 m across");
}

}  // namespace
}  // namespace hvisim
