// Case hugoniot: the shock Hugoniot of the particle model (virtual experiment 2,
// calibration/hugoniot.hpp) for the derived model and the shipped calibrated set of
// Al 6061-T6 and Al 2024-T3, against Us = c0 + s up of the material.
#include "calibration/calibrate.hpp"
#include "calibration/hugoniot.hpp"
#include "materials/materials.hpp"
#include "materials/model_parameters.hpp"
#include "validation/cases.hpp"
#include "validation/format.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace hvisim::validation {
namespace {

constexpr double kC0Tolerance = 0.03;  // the project's targets for a calibrated set
constexpr double kSTolerance = 0.07;
constexpr double kSpacing_m = 1e-4;  // any: the experiment is sized in r0 (docs/materials.md, section 6)

std::string hugoniot_source(const MaterialProperties& m) {
  const std::string base = "Steinberg1996_via_Uintah (built-in material table, docs/materials.md)";
  return m.name == "Al2024-T3" ? base + "; 2024-T3 takes the 2024-T4 fit" : base;
}

// The momentum route's Us (the calibration's), or the front's where the window had too few samples.
double us_of(const HugoniotPoint& p) {
  return std::isfinite(p.us_momentum_m_per_s) ? p.us_momentum_m_per_s : p.us_m_per_s;
}

}  // namespace

void run_hugoniot_case(const ValidationContext& ctx, CaseReport& report) {
  if (ctx.plan) return;  // in-process: nothing to plan
  const HugoniotDomain domain = ctx.quick ? small_hugoniot_domain() : calibration_hugoniot_domain();
  const std::vector<double> ups =
      ctx.quick ? std::vector<double>{1000, 2500} : std::vector<double>{500, 1000, 1500, 2000, 2500, 3000};
  report.description =
      "Symmetric flyer-plate impacts on the particle lattice (virtual experiment 2, docs/materials.md): "
      "the shock speed Us at a few particle speeds up, and the line Us = c0 + s up fitted through them, "
      "against the material's Hugoniot. The calibrated sets were fitted to these lines over 0.5-3 km/s, so "
      "this case checks that the shipped sets still give them (they are the default); the derived model "
      "(parameters = \"derived\": k from the static bulk modulus, LJ 12-6) is expected to be too stiff: its "
      "weak shocks run at the lattice's "
      "longitudinal speed.";
  std::string up_list;
  for (const double up : ups) up_list += (up_list.empty() ? "" : ", ") + fmt::format("{:g}", up / 1e3);
  report.conditions = {
      fmt::format("FCC lattice, shock along [001], r0 = {} mm (the experiment is sized in r0, so the "
                  "result holds at any spacing)",
                  kSpacing_m * 1e3),
      fmt::format("domain {}: W = {:g} r0, flyer {:g} r0, target {:g} r0",
                  ctx.quick ? "small (the tests')" : "of the calibration", domain.width_over_r0,
                  domain.flyer_thickness_over_r0, domain.target_thickness_over_r0),
      "up = " + up_list + " km/s; Us from the column's momentum (the calibration's route)",
      "tolerances: c0 within 3 %, s within 7 %: the project's own targets for a calibrated set (set by the "
      "materials work, not by an external source)"};
  report.data["models"] = nlohmann::json::array();

  for (const char* name : {"Al6061-T6", "Al2024-T3"}) {
    const MaterialProperties* material = find_material(name);
    if (material == nullptr || !material->hugoniot_slope_s)
      throw std::runtime_error(fmt::format("{} has no Hugoniot in the built-in table", name));
    const double c0 = material->bulk_sound_speed_m_per_s;
    const double s = *material->hugoniot_slope_s;
    for (const bool calibrated : {false, true}) {
      ModelSpec spec;
      spec.spacing_m = kSpacing_m;
      spec.parameters = calibrated ? ParameterSource::calibrated : ParameterSource::derived;
      spec.bond = calibrated ? BondModel::ductile : BondModel::brittle;
      const ParticleModel model = derive_particle_model(*material, spec);
      const std::string label = fmt::format("{}, {}", name, calibrated ? "calibrated set" : "derived model");
      ctx.say(fmt::format("  Hugoniot of {}", label));
      std::vector<HugoniotPoint> points;
      for (const double up : ups) {
        if (const int sig = ctx.stop_requested()) throw Interrupted(sig);
        HugoniotPoint p = measure_hugoniot_point(model, LatticeType::fcc, up, domain);
        p.us_m_per_s = us_of(p);
        points.push_back(p);
      }
      const HugoniotFit fit = fit_linear_hugoniot(points);
      nlohmann::json jm = {{"label", label},
                           {"material", name},
                           {"calibrated", calibrated},
                           {"c0_ref_m_s", c0},
                           {"s_ref", s},
                           {"c0_fit_m_s", fit.c0_m_per_s},
                           {"s_fit", fit.s},
                           {"up_m_s", nlohmann::json::array()},
                           {"us_m_s", nlohmann::json::array()}};
      for (const HugoniotPoint& p : points) {
        const double line = c0 + s * p.up_m_per_s;
        jm["up_m_s"].push_back(p.up_m_per_s);
        jm["us_m_s"].push_back(p.us_m_per_s);
        Row row;
        row.quantity = fmt::format("Us at up = {:g} km/s", p.up_m_per_s / 1e3);
        row.conditions = label;
        row.simulated = shown(p.us_m_per_s, 1, "m/s");
        row.reference = shown(line, 1, "m/s") + " (c0 + s up)";
        row.difference = percent_difference(p.us_m_per_s, line);
        row.tolerance = "- (judged on c0 and s)";
        row.source = hugoniot_source(*material);
        row.verdict = Verdict::info;
        row.simulated_value = p.us_m_per_s;
        row.reference_value = line;
        report.rows.push_back(row);
      }
      Row rc;
      rc.quantity = "Hugoniot c0 (fit)";
      rc.conditions = label;
      rc.simulated = shown(fit.c0_m_per_s, 1, "m/s");
      rc.reference = shown(c0, 1, "m/s");
      rc.difference = percent_difference(fit.c0_m_per_s, c0);
      rc.tolerance = percent(kC0Tolerance) + " (project target)";
      rc.source = hugoniot_source(*material);
      // Quick: the small domain and two points cannot judge c0 and s; shown without a verdict.
      rc.verdict = ctx.quick ? Verdict::info : judge_relative(fit.c0_m_per_s, c0, kC0Tolerance);
      rc.simulated_value = fit.c0_m_per_s;
      rc.reference_value = c0;
      if (!calibrated) rc.note = "the derived model is not fitted to the Hugoniot; a miss is expected";
      if (ctx.quick) rc.note += std::string(rc.note.empty() ? "" : "; ") + "quick set: not judged";
      report.rows.push_back(rc);
      Row rs = rc;
      rs.quantity = "Hugoniot s (fit)";
      rs.simulated = shown(fit.s, 1, "");
      rs.reference = shown(s, 1, "");
      rs.difference = percent_difference(fit.s, s);
      rs.tolerance = percent(kSTolerance) + " (project target)";
      rs.verdict = ctx.quick ? Verdict::info : judge_relative(fit.s, s, kSTolerance);
      rs.simulated_value = fit.s;
      rs.reference_value = s;
      report.rows.push_back(rs);
      report.data["models"].push_back(jm);
    }
  }
  report.notes.push_back(
      "The calibration fits the whole line over 0.5-3 km/s (rms deviation of Us), not c0 and s separately; "
      "the model's Hugoniot is curved, so the fitted c0 and s depend on the particle speeds used.");
  if (ctx.quick)
    report.notes.push_back(
        "Quick set: the small domain's front runs only about 5 r0, and two points fix the line, so c0 and s "
        "are shown without a verdict; the full set judges them.");
}

}  // namespace hvisim::validation
