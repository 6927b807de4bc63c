// Case single_wall: a 1 mm Al 6061-T6 sphere at 5 km/s on single Al 6061-T6 walls, one inside
// each band of the JSC handbook's damage rules (single_wall.hpp): perforated, detached spall,
// no detached spall, no spall. P_inf is the Cour-Palais depth (empirical/cour_palais.hpp) with
// the inputs of the handbook's own table (materials.csv, RyanChristiansen2009_TM214789). The
// rules are fits to many tests, so this probes the spall strength at the pulse length and
// strain rate of an impact, where the spall case only probes a plane pulse.
#include "empirical/cour_palais.hpp"
#include "geometry/lattice_sphere.hpp"
#include "validation/cases.hpp"
#include "validation/child_runs.hpp"
#include "validation/format.hpp"
#include "validation/model_choice.hpp"
#include "validation/reference_data.hpp"
#include "validation/run_results.hpp"
#include "validation/scenario_text.hpp"
#include "validation/single_wall.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hvisim::validation {
namespace {

constexpr const char* kMaterial = "Al6061-T6";                         // built-in material of sphere and wall
constexpr const char* kTableMaterial = "Al 6061-T6";                   // its name in materials.csv
constexpr const char* kInputSource = "RyanChristiansen2009_TM214789";  // BLAP Table 1
constexpr double kDiameter_m = 1e-3;
constexpr double kSpeed_m_per_s = 5000;
constexpr double kEndTime_s = 3e-6;  // the spall layer is off the rear face by then (docs/materials.md)
// Particles across the sphere. A lattice sphere's mass jumps by whole shells of lattice points
// (geometry/lattice_sphere.hpp): at d/r0 = 6 a shell lies on the surface and the sphere is 11 %
// heavy (12 % light just above 6). At 4.75 (79 particles) and 5.75 (141) it is within 0.5 % of
// its nominal mass, with the nearest shell 3 % and 1.6 % of the radius away, so the mass-matched
// spacing is d over these.
constexpr double kAcrossQuick = 4.75;
constexpr double kAcrossFull = 5.75;

struct RuleRow {
  const ThresholdRow* row;
  double factor;
};

RuleRow rule(const std::vector<ThresholdRow>& rows, const std::filesystem::path& file, const char* id) {
  const ThresholdRow* r = find_threshold(rows, id);
  if (r == nullptr) throw std::runtime_error(fmt::format("{}: no row {}", file.string(), id));
  const std::optional<double> k = parse_thickness_factor(r->value_text);
  if (!k)
    throw std::runtime_error(fmt::format("{}:{}: {} is not a rule 't >= k P_inf' ('{}')", file.string(),
                                         r->line, id, r->value_text));
  return {r, *k};
}

}  // namespace

void run_single_wall_case(const ValidationContext& ctx, CaseReport& report) {
  const std::filesystem::path thresholds_file = ctx.data_dir / "thresholds_and_observations.csv";
  const std::vector<ThresholdRow> thresholds = read_thresholds(thresholds_file);
  const RuleRow perforation = rule(thresholds, thresholds_file, "TH13");
  const RuleRow detached = rule(thresholds, thresholds_file, "TH12");
  const RuleRow incipient = rule(thresholds, thresholds_file, "TH11");
  const DamageFactors k{perforation.factor, detached.factor, incipient.factor};

  const std::filesystem::path materials_file = ctx.data_dir / "materials.csv";
  const std::vector<MaterialRow> materials = read_material_table(materials_file);
  const MaterialRow& density = material_property(materials, kTableMaterial, "density", kInputSource, "g/cm3");
  const MaterialRow& hardness =
      material_property(materials, kTableMaterial, "brinell_hardness", kInputSource, "HB");
  const MaterialRow& sound =
      material_property(materials, kTableMaterial, "sound_speed_Ct", kInputSource, "km/s");
  const empirical::SingleWallTarget target{.density_kg_per_m3 = *density.value * 1e3,
                                           .brinell_hardness = *hardness.value,
                                           .sound_speed_m_per_s = *sound.value * 1e3};
  const empirical::SingleWallImpact impact{.projectile_density_kg_per_m3 = *density.value * 1e3,
                                           .speed_m_per_s = kSpeed_m_per_s,
                                           .obliquity_rad = 0};
  const double p_inf_m = empirical::cour_palais_penetration_depth_m(target, impact, kDiameter_m);
  const double sphere_mass_kg = target.density_kg_per_m3 * std::numbers::pi / 6 * std::pow(kDiameter_m, 3);

  std::vector<double> factors = probe_wall_factors(k);
  if (ctx.quick) factors = {factors[0], factors[2]};  // a perforated wall and one that holds
  const double spacing_m = mass_matched_sphere_spacing_m(
      LatticeType::fcc, kDiameter_m, kDiameter_m / (ctx.quick ? kAcrossQuick : kAcrossFull));
  const double width_m = (ctx.quick ? 6 : 10) * kDiameter_m;
  const std::vector<ModelChoice> models = compared_models(ctx.quick);

  report.description = fmt::format(
      "A {:g} mm Al 6061-T6 sphere at {:g} km/s on single Al 6061-T6 walls. The JSC handbook's rules say a "
      "wall of t = k P_inf is perforated below k = {:g}, sheds detached spall from its rear face below {:g}, "
      "and does not begin to spall from {:g} up; P_inf is the Cour-Palais semi-infinite penetration depth. "
      "One wall is run inside each band, and its outcome (analysis.json bumper_hole: perforated, "
      "detached_spall) is judged against the band's. The rules are empirical fits over many tests, so the "
      "case probes the spall strength at the short, divergent tension pulse of an impact, where the spall "
      "case probes a plane pulse.",
      kDiameter_m * 1e3, kSpeed_m_per_s / 1e3, k.perforation, k.detached_spall, k.incipient_spall);
  report.conditions = {
      fmt::format(
          "P_inf = {:.3f} mm (Cour-Palais, NASA/TM-2009-214785 Eq. 4-1: rho {} g/cm3, BHN {}, Ct {} km/s "
          "from {} lines {}, {}, {}; projectile of the same density)",
          p_inf_m * 1e3, density.value_text, hardness.value_text, sound.value_text,
          materials_file.filename().string(), density.line, hardness.line, sound.line),
      fmt::format("walls {} wide ({:g} d), free edges; normal impact; measured {:g} us after first contact",
                  shown(width_m, 1e3, "mm"), width_m / kDiameter_m, kEndTime_s * 1e6),
      fmt::format("spacing r0 = {:.4g} mm: {:g} particles across the sphere", spacing_m * 1e3,
                  kDiameter_m / spacing_m)};
  for (const ModelChoice& m : models) report.conditions.push_back("model: " + m.label);

  struct Planned {
    ModelChoice model;
    double factor, thickness_m;
  };
  std::vector<Planned> planned;
  std::vector<ChildRun> runs;
  const std::filesystem::path case_dir = ctx.case_dir(report.name);
  for (const ModelChoice& m : models)
    for (const double f : factors) {
      SphereScenario s;
      s.comment = {
          fmt::format("Single wall of {:g} P_inf, JSC damage rules (thresholds TH11-TH13): written by "
                      "hvisim validate.",
                      f)};
      s.diameter_m = kDiameter_m;
      s.projectile_material = kMaterial;
      s.speed_m_per_s = kSpeed_m_per_s;
      s.plates = {{f * p_inf_m, width_m, 0, kMaterial}};
      s.spacing_m = spacing_m;
      s.parameters = m.parameters;
      s.bond = m.bond;
      s.end_time_s = kEndTime_s;
      s.snapshot_every_s = kEndTime_s / 3;
      const std::string name = fmt::format("wall_{:.0f}_p_inf_{}", 10 * f, m.key);  // wall_26_p_inf_default
      const bool pictures = !ctx.quick && m.key == models.front().key;
      runs.push_back({name, write_case_scenario(case_dir, name, scenario_toml(s)), {}, pictures});
      planned.push_back({m, f, f * p_inf_m});
    }
  ctx.say(fmt::format("  {} runs at r0 = {:.4g} mm", runs.size(), spacing_m * 1e3));
  const std::vector<ChildOutcome> outcomes = run_children(ctx, case_dir, runs);
  count_runs(report, outcomes);

  const auto band_source = [&](double f) {
    const RuleRow& r = f < k.perforation ? perforation : f < k.detached_spall ? detached : incipient;
    return fmt::format("{} ({} {}: \"{}\", {})", r.row->source_key, thresholds_file.filename().string(),
                       r.row->id, r.row->quantity, r.row->value_text);
  };
  const auto band_text = [&](double f) {
    if (f < k.perforation) return fmt::format("t < {:g} P_inf", k.perforation);
    if (f < k.detached_spall) return fmt::format("{:g} <= t/P_inf < {:g}", k.perforation, k.detached_spall);
    if (f < k.incipient_spall)
      return fmt::format("{:g} <= t/P_inf < {:g}", k.detached_spall, k.incipient_spall);
    return fmt::format("t >= {:g} P_inf: not even incipient spall", k.incipient_spall);
  };

  Table table{"Each wall",
              {"model", "t / P_inf", "t", "FCC layers", "rules say", "hvisim", "detached spall",
               "crater depth", "verdict"},
              {}};
  report.data = {{"p_inf_m", p_inf_m},
                 {"sphere_mass_kg", sphere_mass_kg},
                 {"factors",
                  {{"perforation", k.perforation},
                   {"detached_spall", k.detached_spall},
                   {"incipient_spall", k.incipient_spall}}},
                 {"runs", nlohmann::json::array()}};
  int right = 0, judged = 0;
  std::optional<double> built_kg;  // the lattice sphere's mass, from the first finished run
  for (std::size_t r = 0; r < planned.size(); ++r) {
    const Planned& p = planned[r];
    const ChildOutcome& o = outcomes[r];
    const WallOutcome expected = expected_wall_outcome(p.factor, k);
    Row row;
    row.quantity = fmt::format("outcome, t = {:g} P_inf ({})", p.factor, shown(p.thickness_m, 1e3, "mm"));
    row.conditions = p.model.label;
    row.reference = fmt::format("{} ({})", to_string(expected), band_text(p.factor));
    row.tolerance = "the same outcome";
    row.source = band_source(p.factor);
    if (!o.finished) {
      row.simulated = "no result";
      row.verdict = Verdict::error;
      row.note = o.failure;
      report.rows.push_back(row);
      continue;
    }
    const nlohmann::json a = read_analysis(o.dir);
    if (!built_kg) built_kg = number_at(a, "projectile/mass_kg");
    const std::optional<WallOutcome> observed = observed_wall_outcome(a);
    const double spall_kg = number_at(a, "bumper_hole/detached_spall_mass_kg").value_or(0);
    const std::optional<double> crater_m = number_at(a, "bumper_hole/crater_depth_m");
    row.simulated = observed ? std::string(to_string(*observed)) : "not measured";
    if (observed && *observed != WallOutcome::holds && spall_kg > 0)
      row.simulated += fmt::format(" ({:.2f} mg behind the rear face)", spall_kg * 1e6);
    row.difference = !observed ? "-" : *observed == expected ? "agrees" : "differs";
    row.verdict = observed && *observed == expected ? Verdict::pass : Verdict::fail;
    ++judged;
    right += row.verdict == Verdict::pass;
    report.rows.push_back(row);
    table.rows.push_back({p.model.label, fmt::format("{:g}", p.factor), shown(p.thickness_m, 1e3, "mm"),
                          std::to_string(fcc_layers(p.thickness_m, spacing_m)),
                          std::string(to_string(expected)), row.simulated,
                          fmt::format("{:.2f} mg", spall_kg * 1e6),
                          crater_m ? shown(*crater_m, 1e3, "mm") : "-", std::string(to_string(row.verdict))});
    report.data["runs"].push_back(
        {{"model", p.model.key},
         {"label", p.model.label},
         {"factor", p.factor},
         {"thickness_m", p.thickness_m},
         {"expected", to_string(expected)},
         {"observed", observed ? nlohmann::json(to_string(*observed)) : nlohmann::json(nullptr)},
         {"detached_spall_mass_kg", spall_kg},
         {"crater_depth_m", crater_m ? nlohmann::json(*crater_m) : nlohmann::json(nullptr)}});
    if (p.model.key == models.front().key) {
      const std::filesystem::path f = o.dir / "figures" / "radiograph_origin.png";
      std::error_code error;
      if (std::filesystem::exists(f, error)) report.figures.push_back(f);
    }
  }
  report.tables.push_back(table);
  if (built_kg) {
    Row mass;
    mass.quantity = "projectile mass as built";
    mass.conditions = fmt::format("r0 = {:.4g} mm, FCC sphere centred on a lattice point", spacing_m * 1e3);
    mass.simulated = fmt::format("{:.4g} mg", *built_kg * 1e6);
    mass.reference = fmt::format("{:.4g} mg (nominal)", sphere_mass_kg * 1e6);
    mass.difference = percent_difference(*built_kg, sphere_mass_kg);
    mass.tolerance = "-";
    mass.source = "the sphere's volume times the density";
    mass.verdict = Verdict::info;
    mass.note = "the walls are sized with the nominal sphere's P_inf";
    mass.simulated_value = *built_kg;
    mass.reference_value = sphere_mass_kg;
    report.rows.push_back(mass);
    report.data["projectile_mass_built_kg"] = *built_kg;
  }
  Row total;
  total.quantity = "walls with the rules' outcome";
  total.conditions = "all models";
  total.simulated = fmt::format("{} of {}", right, judged);
  total.reference = "-";
  total.tolerance = "-";
  total.source = "the rows above";
  total.verdict = Verdict::info;
  total.simulated_value = judged > 0 ? std::optional(double(right) / judged) : std::nullopt;
  report.rows.push_back(total);

  report.notes.push_back(
      "A detached spall counts from 3 particles' mass behind the rear face (docs/analysis.md). The "
      "spacing is chosen so that the lattice sphere has its nominal mass: a sphere of exactly 6 particles "
      "across is 11 % heavy, since a shell of lattice points lies on its surface.");
  report.notes.push_back(
      "Incipient spall (a crack inside the wall that does not detach) is not measured, so the wall above the "
      "incipient-spall factor is judged as the one below it: it holds with no detached spall.");
  report.notes.push_back(
      "Crater depths are shown, not judged: P_inf is the depth in a semi-infinite wall, and the rules say "
      "nothing of a finite wall's crater.");
  if (const ThresholdRow* gehring = find_threshold(thresholds, "TH14"))
    report.notes.push_back(fmt::format(
        "Not run: {} ({}: {} {}, {}), which needs the model's own crater depth in a thick wall first.",
        gehring->id, gehring->source_key, gehring->quantity, gehring->value_text, gehring->condition));
}

}  // namespace hvisim::validation
