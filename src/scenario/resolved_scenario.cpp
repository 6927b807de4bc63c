// Writing a Scenario back as TOML, with every value in SI and its unit in a comment
// (the scenario.resolved.toml of a run).
#include <fmt/format.h>

#include "core/units.hpp"
#include "scenario/material_section.hpp"
#include "scenario/scenario_loader.hpp"
#include "scenario/toml_writer.hpp"

namespace hvisim {
namespace {

std::string_view shape_name(ProjectileShape shape) {
  switch (shape) {
    case ProjectileShape::sphere:
      return "sphere";
    case ProjectileShape::cylinder:
      return "cylinder";
    case ProjectileShape::cuboid:
      return "cuboid";
  }
  return "sphere";
}

std::string_view material_comment(std::string_view name, const Scenario& scenario) {
  return find_user_material(name, scenario.materials) ? "the file's own material, [[material]] below"
                                                      : "built-in material";
}

void write_projectile(const ProjectileSpec& projectile, const Scenario& scenario, TomlWriter& writer) {
  writer.header("[projectile]");
  writer.text("shape", shape_name(projectile.shape), "sphere | cylinder | cuboid");
  if (projectile.shape != ProjectileShape::cuboid)
    writer.quantity("diameter", projectile.diameter_m, units::kLength);
  if (projectile.shape == ProjectileShape::cylinder)
    writer.quantity("length", projectile.length_m, units::kLength);
  if (projectile.shape == ProjectileShape::cuboid)
    writer.line("size",
                fmt::format("[{}, {}, {}]", toml_float(projectile.size_m[0]),
                            toml_float(projectile.size_m[1]), toml_float(projectile.size_m[2])),
                "m, edges along x, y, z");
  writer.text("material", projectile.material, material_comment(projectile.material, scenario));
  writer.quantity("speed", projectile.speed_m_per_s, units::kSpeed);
  writer.angle("obliquity", projectile.obliquity_rad);
  writer.angle("pitch", projectile.pitch_rad);
}

void write_plate(const PlateSpec& plate, bool is_first, const Scenario& scenario, TomlWriter& writer) {
  writer.header("[[plate]]");
  writer.quantity("thickness", plate.thickness_m, units::kLength);
  writer.quantity("width", plate.width_m, units::kLength);
  writer.text("material", plate.material, material_comment(plate.material, scenario));
  writer.quantity("gap", plate.gap_m, units::kLength, is_first ? "not used for the first plate" : "");
  writer.text("edge", plate.edge == PlateEdge::clamped ? "clamped" : "free", "free | clamped");
}

void write_model(const ModelSpec& model, TomlWriter& writer) {
  writer.header("[model]");
  writer.text("method", "dem", "dem");
  writer.quantity("spacing", model.spacing_m, units::kLength);
  writer.text("lattice", model.lattice == LatticeType::hcp ? "hcp" : "fcc", "fcc | hcp");
  writer.text("parameters", parameter_source_name(model.parameters), "auto | derived | calibrated");
  if (model.stiffness_N_per_m) writer.quantity("stiffness", *model.stiffness_N_per_m, units::kStiffness);
  if (model.epsilon_J) writer.quantity("epsilon", *model.epsilon_J, units::kEnergy);
  if (model.sigma_m) writer.quantity("sigma", *model.sigma_m, units::kLength);
  if (model.mie_n) writer.quantity("mie_n", *model.mie_n, units::kDimensionless);
  if (model.mie_m) writer.quantity("mie_m", *model.mie_m, units::kDimensionless);
  writer.text("bond", bond_model_name(model.bond), "brittle | ductile | deviatoric");
  if (model.failure_strain) writer.quantity("failure_strain", *model.failure_strain, units::kDimensionless);
  if (model.yield_strain) writer.quantity("yield_strain", *model.yield_strain, units::kDimensionless);
  if (model.hardening) writer.quantity("hardening", *model.hardening, units::kDimensionless, "of k");
  if (model.cavitation_strain)
    writer.quantity("cavitation_strain", *model.cavitation_strain, units::kDimensionless);
  if (model.cavitation_time_s) writer.quantity("cavitation_time", *model.cavitation_time_s, units::kTime);
  if (model.cavitation_exponent)
    writer.quantity("cavitation_exponent", *model.cavitation_exponent, units::kDimensionless);
  if (model.mass_kg) writer.quantity("mass", *model.mass_kg, units::kMass);
  writer.quantity("skin_fraction", model.skin_fraction, units::kDimensionless, "of the spacing");
  writer.quantity("dt_safety", model.dt_safety, units::kDimensionless);
  writer.quantity("max_step_fraction", model.max_step_fraction, units::kDimensionless,
                  "of the spacing per step");
}

void write_run(const RunSpec& run, TomlWriter& writer) {
  writer.header("[run]");
  writer.quantity("end_time", run.end_time_s, units::kTime);
  if (run.dt_s) {
    writer.quantity("dt", *run.dt_s, units::kTime);
  } else {
    writer.text("dt", "auto", "chosen from the stability limits");
  }
  writer.quantity("snapshot_every", run.snapshot_every_s, units::kTime);
  writer.quantity("energy_every", run.energy_every_s, units::kTime,
                  run.energy_every_s == 0.0 ? "0 = automatic" : "");
  writer.line("threads", fmt::format("{}", run.threads), run.threads == 0 ? "0 = OpenMP default" : "threads");
  writer.quantity("checkpoint_every", run.checkpoint_every_s, units::kTime,
                  run.checkpoint_every_s == 0.0 ? "0 = only when interrupted" : "");
  writer.quantity("max_energy_drift", run.max_energy_drift, units::kDimensionless, "instability guard");
  writer.line("sleep_until_reached", run.sleep_until_reached ? "true" : "false",
              "bodies at rest are not computed until something comes near");
}

}  // namespace

std::string resolved_scenario_toml(const Scenario& scenario) {
  TomlWriter writer;
  writer.comment("Resolved scenario: every value hvisim uses, in SI units.");
  if (!scenario.source_file.empty())
    writer.comment(fmt::format("Read from {}", scenario.source_file.string()));
  write_projectile(scenario.projectile, scenario, writer);
  for (std::size_t i = 0; i < scenario.plates.size(); ++i)
    write_plate(scenario.plates[i], i == 0, scenario, writer);
  for (const UserMaterial& material : scenario.materials) write_material(material, "[[material]]", writer);
  write_model(scenario.model, writer);
  write_run(scenario.run, writer);
  writer.header("[output]");
  writer.text("dir", scenario.output.dir.string(), "folder for the run's files");
  return std::move(writer).result();
}

}  // namespace hvisim
