// Case spall: the tension the calibrated sets sustain in the spall test (virtual
// experiment 3, calibration/spall.hpp), with the ductile and the deviatoric bond, against
// the material's spall strength (materials/spall_strength.hpp: Grady's energy limit where no
// measured value is known), with the calibration's 15 % tolerance.
#include "calibration/lattice_elasticity.hpp"
#include "calibration/spall.hpp"
#include "materials/materials.hpp"
#include "materials/model_parameters.hpp"
#include "materials/spall_strength.hpp"
#include "validation/cases.hpp"
#include "validation/format.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace hvisim::validation {
namespace {

// The typical literature range at plate-impact strain rates, shown beside the verdict
// (docs/materials.md); no measured spall strength for these alloys is in data/validation.
constexpr double kLiteratureLow_Pa = 1.0e9;
constexpr double kLiteratureHigh_Pa = 1.7e9;
// The acceptance tolerance of a calibrated set's spall strength [ours: the materials work's target].
constexpr double kSpallTolerance = 0.15;

}  // namespace

void run_spall_case(const ValidationContext& ctx, CaseReport& report) {
  if (ctx.plan) return;  // in-process: nothing to plan
  SpallOptions options;
  if (ctx.quick) {  // the tests' domain: 38,000 particles instead of 102,000
    options.width_over_r0 = 52;
    options.flyer_thickness_over_r0 = 3;
    options.target_thickness_over_r0 = 7;
  }
  const std::string plate_impact_range =
      fmt::format("{:g}-{:g} GPa", kLiteratureLow_Pa * 1e-9, kLiteratureHigh_Pa * 1e-9);
  report.description = fmt::format(
      "A thin flyer on a thicker target of the same calibrated model, ductile and deviatoric bond (virtual "
      "experiment 3, docs/materials.md); the largest tension sustained across an interior plane of the "
      "central column is the model's spall strength. It is judged against the material's spall strength: "
      "no measured value for these alloys is in data/validation (its README lists it under Not found), so "
      "it is Grady's energy limit sqrt(2 rho c0^2 Y eps_c), eps_c = {:g}, from the material's own "
      "properties (materials/spall_strength.hpp). The typical range at plate-impact rates, {}, is shown "
      "beside it.",
      kGradyCriticalStrainAluminium, plate_impact_range);
  report.conditions = {
      fmt::format("calibrated sets, ductile and deviatoric bonds, FCC, r0 = 0.1 mm; slabs W = {:g} r0, "
                  "flyer {:g} r0, target {:g} r0",
                  options.width_over_r0, options.flyer_thickness_over_r0, options.target_thickness_over_r0),
      "impact speed chosen as the calibration does: the release can pull twice the limit 3 K eps of the "
      "bond law (the ductile plateau, the deviatoric cavitation strain; clamped to 200-4000 m/s)"};
  report.data["materials"] = nlohmann::json::array();
  for (const BondModel bond : {BondModel::ductile, BondModel::deviatoric}) {
    // 2017-T4's set has no deviatoric factors (no UTS known): its bond takes the derived
    // strains on the calibrated lattice, and the spall limit is its own all the same.
    for (const char* name : {"Al6061-T6", "Al2024-T3", "Al2017-T4"}) {
      if (const int sig = ctx.stop_requested()) throw Interrupted(sig);
      const bool deviatoric = bond == BondModel::deviatoric;
      const MaterialProperties* material = find_material(name);
      if (material == nullptr) throw std::runtime_error(fmt::format("no built-in material {}", name));
      ModelSpec spec;
      spec.spacing_m = 1e-4;
      spec.parameters = ParameterSource::calibrated;
      spec.bond = bond;
      const ParticleModel m = derive_particle_model(*material, spec);
      const LatticeElasticity e = measure_lattice_elasticity(m, LatticeType::fcc);
      // The bond strain at which the law stops carrying more (as calibrate.cpp): the end of
      // the ductile hardening branch, or the deviatoric cavitation strain.
      const double bond_strain =
          deviatoric ? m.cavitation_strain
                     : m.yield_strain + m.hardening * (m.failure_strain - m.yield_strain) / (1 + m.hardening);
      const double plateau_Pa = 3 * e.bulk_modulus_Pa * bond_strain;
      SpallOptions o = options;
      o.impact_speed_m_per_s =
          std::clamp(4 * plateau_Pa / (e.density_kg_per_m3 * e.longitudinal_speed_m_per_s), 200.0, 4000.0);
      ctx.say(fmt::format("  spall test of {} ({} bond) at {:.0f} m/s", name, bond_model_name(bond),
                          o.impact_speed_m_per_s));
      const SpallResult r = measure_spall(m, LatticeType::fcc, o);
      const std::string conditions = fmt::format("{}, calibrated set, {} bond, impact {:.0f} m/s", name,
                                                 bond_model_name(bond), o.impact_speed_m_per_s);
      Row row;
      row.quantity = "spall strength (sustained tension)";
      row.conditions = conditions;
      row.simulated = shown(r.spall_strength_Pa, 1e-9, "GPa");
      const double target_Pa = spall_strength_Pa(*material);
      row.reference = fmt::format("{} ({}; plate-impact tests: typically {})", shown(target_Pa, 1e-9, "GPa"),
                                  spall_strength_origin(*material), plate_impact_range);
      row.difference = percent_difference(r.spall_strength_Pa, target_Pa);
      row.tolerance = percent(kSpallTolerance);
      row.source = fmt::format("{}'s properties (built-in table: {}); Grady, J. Mech. Phys. Solids 36 (1988)",
                               name, material->sources);
      row.verdict = judge_relative(r.spall_strength_Pa, target_Pa, kSpallTolerance);
      row.simulated_value = r.spall_strength_Pa;
      row.reference_value = target_Pa;
      row.note =
          (deviatoric ? fmt::format("the deviatoric bond's cavitation limit 3 K eps_c is {:.3g} GPa here; ",
                                    plateau_Pa * 1e-9)
                      : fmt::format("the ductile bond law's plateau 3 K eps is {:.3g} GPa here; ",
                                    plateau_Pa * 1e-9)) +
          (r.spalled                                 ? "bonds broke: the value is the model's strength"
           : r.spall_strength_Pa >= 0.9 * plateau_Pa ? "the tension saturated at it: the model's strength"
                                                     : "no bond broke: the value is a lower bound");
      report.rows.push_back(row);
      Row pull = row;
      pull.quantity = "spall strength (free-surface pull-back)";
      pull.simulated = shown(r.pullback_strength_Pa, 1e-9, "GPa");
      pull.difference = percent_difference(r.pullback_strength_Pa, target_Pa);
      pull.tolerance = "-";
      pull.verdict = Verdict::info;  // the lattice's free surface does not show what it sustains inside
      pull.simulated_value = r.pullback_strength_Pa;
      if (r.pullback) {
        pull.note = "1/2 rho0 c (u_max - u_min), the experimenters' estimate";
      } else {  // the free face only slows down: no spall signal to read
        pull.simulated = "no pull-back in the record";
        pull.difference = "-";
        pull.simulated_value.reset();
        pull.note = "";
      }
      report.rows.push_back(pull);
      report.data["materials"].push_back(
          {{"material", name},
           {"bond_model", bond_model_name(bond)},
           {"sustained_tension_Pa", r.spall_strength_Pa},
           {"pullback_Pa", r.pullback ? nlohmann::json(r.pullback_strength_Pa) : nlohmann::json(nullptr)},
           {"plateau_Pa", plateau_Pa},
           {"spall_strength_Pa", target_Pa},
           {"spall_strength_origin", spall_strength_origin(*material)},
           {"literature_low_Pa", kLiteratureLow_Pa},
           {"literature_high_Pa", kLiteratureHigh_Pa}});
    }
  }
  report.notes.push_back(
      "The ductile bond yields on its own stretch, so hydrostatic tension (spall) saturates at the same "
      "3 K eps as uniaxial tension: a set that matches the tension test is several times too weak in "
      "spall (docs/materials.md, What the model cannot represent).");
  report.notes.push_back(
      "The deviatoric bond yields on its stretch less the mean stretch of its neighbourhood, so hydrostatic "
      "tension does not yield it; it breaks at the cavitation strain set from the material's spall "
      "strength (docs/materials.md, The deviatoric bond). Its calibrated sets match the tension test too.");
}

}  // namespace hvisim::validation
