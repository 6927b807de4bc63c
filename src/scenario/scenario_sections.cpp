// The rules of each scenario section: which keys are required, their dimensions, ranges and defaults.
#include "scenario/scenario_sections.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "scenario/material_section.hpp"
#include "scenario/scenario_schema.hpp"
#include "scenario/table_reader.hpp"

namespace hvisim {
namespace {

using units::kAngle;
using units::kDimensionless;
using units::kEnergy;
using units::kLength;
using units::kMass;
using units::kSpeed;
using units::kStiffness;
using units::kTime;

// The size keys each projectile shape takes; the others are an error for that shape.
struct ShapeRule {
  std::string_view name;
  ProjectileShape shape;
  std::span<const std::string_view> size_keys;
};

constexpr std::array<std::string_view, 3> kAllSizeKeys{"diameter", "length", "size"};
constexpr std::array<std::string_view, 1> kSphereKeys{"diameter"};
constexpr std::array<std::string_view, 2> kCylinderKeys{"diameter", "length"};
constexpr std::array<std::string_view, 1> kCuboidKeys{"size"};
constexpr std::array kShapeRules{
    ShapeRule{"sphere", ProjectileShape::sphere, kSphereKeys},
    ShapeRule{"cylinder", ProjectileShape::cylinder, kCylinderKeys},
    ShapeRule{"cuboid", ProjectileShape::cuboid, kCuboidKeys},
};
constexpr std::array<std::string_view, 3> kShapeNames{"sphere", "cylinder", "cuboid"};
constexpr std::array<std::string_view, 2> kEdgeNames{"free", "clamped"};
constexpr std::array<std::string_view, 2> kLatticeNames{"fcc", "hcp"};
constexpr std::array<std::string_view, 1> kMethodNames{"dem"};
constexpr std::array<std::string_view, 3> kBondNames{"brittle", "ductile", "deviatoric"};
constexpr std::array<std::string_view, 3> kParameterNames{"auto", "derived", "calibrated"};

constexpr Bounds kSpeedBounds{"0", false, "100 km/s", true};
constexpr Bounds kObliquityBounds{"0 deg", true, "90 deg", false};
constexpr Bounds kPitchBounds{"-90 deg", false, "90 deg", true};

std::span<const std::string_view> section_keys(std::string_view name) { return find_section(name)->keys; }

const ShapeRule* find_shape_rule(std::string_view name) {
  for (const auto& rule : kShapeRules)
    if (rule.name == name) return &rule;
  return nullptr;
}

void read_projectile_size(TableReader& reader, const ShapeRule& rule, ProjectileSpec& projectile) {
  for (const std::string_view key : kAllSizeKeys) {
    const bool used = std::find(rule.size_keys.begin(), rule.size_keys.end(), key) != rule.size_keys.end();
    if (!used && reader.has(key))
      reader.report(key, fmt::format("not used by shape \"{}\" (a {} takes: {})", rule.name, rule.name,
                                     join_names(rule.size_keys)));
  }
  if (rule.shape == ProjectileShape::cuboid) {
    projectile.size_m = reader.required_quantity_triple("size", kLength, "[\"10 mm\", \"10 mm\", \"5 mm\"]")
                            .value_or(std::array<double, 3>{0, 0, 0});
    return;
  }
  projectile.diameter_m = reader.required_quantity("diameter", kLength, kPositive, "9.53 mm").value_or(0.0);
  if (rule.shape == ProjectileShape::cylinder)
    projectile.length_m = reader.required_quantity("length", kLength, kPositive, "20 mm").value_or(0.0);
}

// Whether the string key of a run table is a time with a unit (as opposed to a misspelt keyword).
bool parses_as_quantity(std::string_view text) {
  try {
    units::parse_quantity(text);
    return true;
  } catch (const units::UnitError&) {
    return false;
  }
}

}  // namespace

ProjectileSpec read_projectile(const toml::table& table, const std::filesystem::path& base_dir,
                               std::vector<UserMaterial>& materials, Diagnostics& diagnostics) {
  TableReader reader(table, "projectile", "[projectile]", diagnostics);
  reader.reject_unknown_keys(section_keys("projectile"), "[projectile]");
  ProjectileSpec projectile;

  const auto shape_name = reader.has("shape") ? reader.choice("shape", kShapeNames) : std::string("sphere");
  if (shape_name) {
    const ShapeRule& rule = *find_shape_rule(*shape_name);
    projectile.shape = rule.shape;
    read_projectile_size(reader, rule, projectile);
  } else {
    reader.quantity("diameter", kLength, kPositive);
    reader.quantity("length", kLength, kPositive);
  }

  projectile.material = read_body_material(reader, base_dir, materials).value_or("");
  projectile.speed_m_per_s =
      reader.required_quantity("speed", kSpeed, kSpeedBounds, "6.7 km/s").value_or(0.0);
  projectile.obliquity_rad = reader.quantity("obliquity", kAngle, kObliquityBounds).value_or(0.0);
  projectile.pitch_rad = reader.quantity("pitch", kAngle, kPitchBounds).value_or(0.0);
  return projectile;
}

PlateSpec read_plate(const toml::table& table, std::size_t index, const std::filesystem::path& base_dir,
                     std::vector<UserMaterial>& materials, Diagnostics& diagnostics) {
  const std::string name = fmt::format("plate[{}]", index);
  TableReader reader(table, name, name, diagnostics);
  reader.reject_unknown_keys(section_keys("plate"), "[[plate]]");
  PlateSpec plate;
  plate.thickness_m = reader.required_quantity("thickness", kLength, kPositive, "2 mm").value_or(0.0);
  plate.width_m = reader.required_quantity("width", kLength, kPositive, "40 mm").value_or(0.0);
  plate.material = read_body_material(reader, base_dir, materials).value_or("");
  const double gap_m = reader.quantity("gap", kLength, kNonNegative).value_or(0.0);
  plate.gap_m = index == 0 ? 0.0 : gap_m;  // the first plate has no previous plate to be apart from
  if (reader.choice("edge", kEdgeNames).value_or("free") == "clamped") plate.edge = PlateEdge::clamped;
  return plate;
}

ModelSpec read_model(const toml::table& table, Diagnostics& diagnostics) {
  TableReader reader(table, "model", "[model]", diagnostics);
  reader.reject_unknown_keys(section_keys("model"), "[model]");
  ModelSpec model;
  reader.choice("method", kMethodNames, "other methods such as \"sph\" are planned; only \"dem\" exists now");

  const auto spacing = reader.quantity("spacing", kLength, kPositive);
  model.sigma_m = reader.quantity("sigma", kLength, kPositive);
  if (!reader.has("spacing") && !reader.has("sigma"))
    reader.report_missing("spacing", "a length, e.g. \"0.2 mm\"; or give sigma, and spacing = 2^(1/6) sigma");
  const std::optional<double> spacing_from_sigma =
      model.sigma_m ? std::optional<double>(std::pow(2.0, 1.0 / 6.0) * *model.sigma_m) : std::nullopt;
  if (spacing && spacing_from_sigma && std::abs(*spacing - *spacing_from_sigma) > 1e-9 * *spacing)
    reader.report("spacing",
                  fmt::format("disagrees with sigma: spacing = 2^(1/6) sigma = {}; give only one of them",
                              units::format_si(*spacing_from_sigma, kLength)));
  model.spacing_m = spacing.value_or(spacing_from_sigma.value_or(0.0));

  if (reader.choice("lattice", kLatticeNames).value_or("fcc") == "hcp") model.lattice = LatticeType::hcp;
  const std::string parameters = reader.choice("parameters", kParameterNames).value_or("auto");
  if (parameters == "derived") model.parameters = ParameterSource::derived;
  if (parameters == "calibrated") model.parameters = ParameterSource::calibrated;
  model.stiffness_N_per_m = reader.quantity("stiffness", kStiffness, kPositive);
  model.epsilon_J = reader.quantity("epsilon", kEnergy, kPositive);
  model.failure_strain = reader.quantity("failure_strain", kDimensionless, {"0", false, "1", false});
  const std::string bond = reader.choice("bond", kBondNames).value_or("brittle");
  if (bond == "ductile") model.bond = BondModel::ductile;
  if (bond == "deviatoric") model.bond = BondModel::deviatoric;
  model.yield_strain = reader.quantity("yield_strain", kDimensionless, {"0", false, "1", false});
  model.hardening = reader.quantity("hardening", kDimensionless, {"-1", false, "1", true});
  model.cavitation_strain = reader.quantity("cavitation_strain", kDimensionless, {"0", false, "1", false});
  for (const char* key : {"yield_strain", "hardening"})
    if (reader.has(key) && !has_plastic_bonds(model.bond))
      reader.report(key,
                    "applies only to bond = \"ductile\" or \"deviatoric\"; the brittle bond has no "
                    "plastic branch");
  if (model.hardening && *model.hardening < 0 && model.bond != BondModel::deviatoric)
    reader.report("hardening",
                  "a negative hardening (a softening bond) applies only to bond = \"deviatoric\", where it "
                  "offsets the lattice's own hardening (docs/model.md section 2c); the ductile bond takes 0 "
                  "to 1");
  model.cavitation_time_s = reader.quantity("cavitation_time", kTime, kNonNegative);
  model.cavitation_exponent =
      reader.quantity("cavitation_exponent", kDimensionless, {"0.5", true, "8", true});
  for (const char* key : {"cavitation_strain", "cavitation_time", "cavitation_exponent"})
    if (reader.has(key) && model.bond != BondModel::deviatoric)
      reader.report(key,
                    "applies only to bond = \"deviatoric\" (the bond breaks when its elastic "
                    "stretch / r0 exceeds cavitation_strain, for cavitation_time if set)");
  model.mie_n = reader.quantity("mie_n", kDimensionless, {"1", false, "48", true});
  model.mie_m = reader.quantity("mie_m", kDimensionless, {"0", false, "24", true});
  if (model.mie_n.value_or(12.0) <= model.mie_m.value_or(6.0))
    reader.report("mie_m", fmt::format("must be below mie_n (now {} and {}): the repulsive exponent n is the "
                                       "larger one, e.g. mie_n = 12, mie_m = 6",
                                       model.mie_n.value_or(12.0), model.mie_m.value_or(6.0)));
  if (model.sigma_m && (model.mie_n || model.mie_m))
    reader.report("sigma", "sigma is the LJ 12-6 length; with mie_n/mie_m give the spacing instead");
  model.mass_kg = reader.quantity("mass", kMass, kPositive);
  model.skin_fraction =
      reader.quantity("skin_fraction", kDimensionless, {"0", false, "1", true}).value_or(0.3);
  model.dt_safety = reader.quantity("dt_safety", kDimensionless, {"0", false, "0.5", true}).value_or(0.05);
  model.max_step_fraction =
      reader.quantity("max_step_fraction", kDimensionless, {"0", false, "0.1", true}).value_or(0.01);
  return model;
}

RunSpec read_run(const toml::table& table, Diagnostics& diagnostics) {
  TableReader reader(table, "run", "[run]", diagnostics);
  reader.reject_unknown_keys(section_keys("run"), "[run]");
  RunSpec run;
  run.end_time_s = reader.required_quantity("end_time", kTime, kPositive, "10 us").value_or(0.0);

  const auto* dt_text = table.get_as<std::string>("dt");
  if (dt_text != nullptr && dt_text->get() != "auto" && !parses_as_quantity(dt_text->get()))
    reader.report("dt", fmt::format("expected \"auto\" or {}", units::describe(kTime)));
  else if (!reader.holds_string("dt", "auto"))
    run.dt_s = reader.quantity("dt", kTime, kPositive);

  run.snapshot_every_s = reader.quantity("snapshot_every", kTime, kPositive).value_or(run.end_time_s / 10.0);
  run.energy_every_s = reader.quantity("energy_every", kTime, kNonNegative).value_or(0.0);
  run.threads = static_cast<int>(reader.integer("threads", 0, std::numeric_limits<int>::max()).value_or(0));
  run.checkpoint_every_s =
      reader.quantity("checkpoint_every", kTime, kNonNegative).value_or(run.end_time_s / 5.0);
  run.max_energy_drift = reader.quantity("max_energy_drift", kDimensionless, {"0", false, "1", true})
                             .value_or(run.max_energy_drift);
  run.sleep_until_reached = reader.boolean("sleep_until_reached").value_or(run.sleep_until_reached);
  return run;
}

OutputSpec read_output(const toml::table* table, const std::filesystem::path& default_dir,
                       const std::filesystem::path& base_dir, Diagnostics& diagnostics) {
  std::filesystem::path dir = default_dir;
  if (table != nullptr) {
    TableReader reader(*table, "output", "[output]", diagnostics);
    reader.reject_unknown_keys(section_keys("output"), "[output]");
    if (const auto text = reader.string("dir", "a folder path")) {
      if (text->empty()) reader.report("dir", "must not be empty");
      if (std::any_of(text->begin(), text->end(), [](unsigned char c) { return c < 0x20 || c == 0x7f; }))
        reader.report("dir", "must not contain control characters");
      dir = *text;
    }
  }
  return OutputSpec{std::filesystem::absolute(base_dir / dir).lexically_normal()};
}

}  // namespace hvisim
