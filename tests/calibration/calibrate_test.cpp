// The calibration loop on the test-size domain: it moves c0 and s towards the
// material's values, scales k as documented, and rejects bad options.
#include "calibration/calibrate.hpp"
#include "materials/spall_strength.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <string>

namespace hvisim {
namespace {

CalibrationOptions quick_options() {
  CalibrationOptions o;
  o.spacing_m = 1e-4;
  use_quick_sizes(o);
  o.strength_tests = false;  // tested on their own (tension_test_test, spall_test) and by the CLI test
  return o;
}

TEST(Calibration, RescaledFitBringsTheHugoniotCloserToTheMaterialsLine) {
  const MaterialProperties& al = *find_material("Al6061-T6");
  const CalibrationResult r = calibrate_material(al, quick_options());
  ASSERT_GE(r.steps.size(), 3u);  // two candidates, then one or two refinement sweeps
  ASSERT_LE(r.steps.size(), 4u);
  const double c0 = al.bulk_sound_speed_m_per_s, s = *al.hugoniot_slope_s;
  // The sweeps start at the k whose longitudinal speed is c0 (weak shocks run at it),
  // not at the derived k (K = rho c0^2), whose 12-6 lattice is about sqrt(1.5) c0 fast.
  ModelSpec spec;
  spec.parameters = ParameterSource::derived;  // the derivation itself
  spec.spacing_m = 1e-4;
  const ParticleModel derived = derive_particle_model(al, spec);
  const double c_long = measure_lattice_elasticity(derived, LatticeType::fcc).longitudinal_speed_m_per_s;
  EXPECT_GT(c_long, 1.15 * c0);
  EXPECT_EQ(r.steps.front().mie_n, 12.0);
  EXPECT_NEAR(r.steps.front().stiffness_N_per_m, derived.stiffness_N_per_m * std::pow(c0 / c_long, 2),
              1e-9 * derived.stiffness_N_per_m);
  EXPECT_NEAR(r.steps.front().c0_m_per_s, c0, 0.1 * c0);
  const auto deviation = [&](const Hugoniot& h) {
    double sum = 0;
    for (const HugoniotPoint& p : h.points) {
      const double us = std::isfinite(p.us_momentum_m_per_s) ? p.us_momentum_m_per_s : p.us_m_per_s;
      sum += std::pow(us - (c0 + s * p.up_m_per_s), 2);
    }
    return std::sqrt(sum / static_cast<double>(h.points.size()));
  };
  EXPECT_NEAR(deviation(r.hugoniot), r.rms_deviation_m_per_s, 1e-9 * r.rms_deviation_m_per_s);
  // The result is the measured refinement sweep of the smallest misfit, and that
  // misfit is the one of its own fitted line.
  std::size_t best = 2;
  for (std::size_t i = 2; i < r.steps.size(); ++i)
    if (r.steps[i].best_misfit < r.steps[best].best_misfit) best = i;
  EXPECT_EQ(r.hugoniot_misfit, r.steps[best].best_misfit);
  EXPECT_EQ(r.rms_deviation_m_per_s, r.steps[best].best_rms_deviation_m_per_s);
  CalibrationOptions o = quick_options();
  HugoniotFit measured;
  measured.c0_m_per_s = *r.measured.c0_m_per_s;
  measured.s = *r.measured.s;
  EXPECT_DOUBLE_EQ(hugoniot_misfit(measured, r.targets, o), r.hugoniot_misfit);
  // Each candidate's predicted misfit is the smallest over its rescalings, so the
  // chosen candidate's is below the first sweep's unscaled one.
  EXPECT_LT(r.steps[0].best_misfit, hugoniot_misfit({r.steps[0].c0_m_per_s, r.steps[0].s, 0}, r.targets, o));
  // Calibrated: within 5 % of the line on average; the papers' model with k from
  // K = rho c0^2 is about 20 % off.
  EXPECT_LT(r.rms_deviation_m_per_s, 0.05 * (c0 + s * 2000));
  EXPECT_GT(r.steps.front().best_rms_deviation_m_per_s, 0.0);
  EXPECT_LT(r.stiffness_factor, 0.9);  // k falls: weak shocks run at the longitudinal speed
  EXPECT_NEAR(r.model.epsilon_J, r.model.stiffness_N_per_m * 1e-8 / (r.model.mie_n * r.model.mie_m),
              1e-12 * r.model.epsilon_J);
  EXPECT_EQ(*r.measured.c0_m_per_s, r.steps.back().c0_m_per_s);
}

// The deviatoric bond's strength fit (calibrate.cpp: fit_deviatoric_strength) on the
// quick bar of `hvisim calibrate --quick`: the derived hardening overshoots the UTS (the
// lattice hardens by itself), the search brings it within its tolerance, and the
// result is the model and bar of the run it kept.
TEST(Calibration, DeviatoricHardeningIsSetForTheTensileStrength) {
  const MaterialProperties& al = *find_material("Al6061-T6");
  CalibrationOptions o;
  use_quick_sizes(o);
  o.bond = BondModel::deviatoric;
  o.exponent_sums = {18};  // one sweep: the Hugoniot is not what this test is about
  o.refinement_sweeps = 0;
  o.up_m_per_s = {1000, 2000};
  int notes = 0;
  o.on_tension = [&](const ParticleModel&, const TensionResult&) { ++notes; };
  const CalibrationResult r = calibrate_material(al, o);
  const double target = *al.ultimate_tensile_strength_Pa;
  std::string runs;
  for (const StrengthRun& run : r.strength_runs)
    runs += " h " + std::to_string(run.hardening) + " eps_f " + std::to_string(run.failure_strain) + " UTS " +
            std::to_string(run.tensile_strength_Pa / 1e6) + " MPa break " +
            std::to_string(run.strain_at_break);
  SCOPED_TRACE("strength runs:" + runs);
  ASSERT_GE(r.strength_runs.size(), 2u);
  EXPECT_EQ(notes, static_cast<int>(r.strength_runs.size()));
  EXPECT_LE(r.strength_runs.size(), static_cast<std::size_t>(o.max_strength_runs));
  // The first run has the derived (ductile) hardening, and its bar is too strong.
  EXPECT_GT(r.strength_runs.front().hardening, 0.0);
  EXPECT_GT(r.strength_runs.front().tensile_strength_Pa, (1 + o.strength_tolerance) * target);
  EXPECT_LT(r.model.hardening, r.strength_runs.front().hardening);
  // Every run stays above the softest hardening (with its margin); the search ends within
  // the tolerance, at that bound, or after its last run. (This small bar is noisy: its
  // UTS is not monotonic in h, and here it ends at the bound. The full bar of
  // `ctest -L calibration` reaches the tolerance, docs/materials.md.)
  const auto softest = [&](double failure_strain) {
    return o.softest_hardening_margin * -r.model.yield_strain / (2 * failure_strain);
  };
  bool kept = false, any_within = false;
  double nearest = INFINITY;
  for (const StrengthRun& run : r.strength_runs) {
    EXPECT_GE(run.hardening, softest(run.failure_strain) * (1 + 1e-12));
    kept |= run.hardening == r.model.hardening && run.failure_strain == r.model.failure_strain &&
            run.tensile_strength_Pa == *r.measured.tensile_strength_Pa;
    any_within |= std::abs(run.tensile_strength_Pa / target - 1) <= o.strength_tolerance;
    nearest = std::min(nearest, std::abs(run.tensile_strength_Pa - target));
  }
  EXPECT_TRUE(kept);
  const StrengthRun& last = r.strength_runs.back();
  EXPECT_TRUE(any_within || std::abs(last.hardening / softest(last.failure_strain) - 1) < 1e-12 ||
              r.strength_runs.size() == static_cast<std::size_t>(o.max_strength_runs));
  if (any_within)
    EXPECT_LE(std::abs(*r.measured.tensile_strength_Pa / target - 1), o.strength_tolerance);
  else
    EXPECT_EQ(std::abs(*r.measured.tensile_strength_Pa - target), nearest);
  EXPECT_EQ(r.failure_strain_factor, r.model.failure_strain / *al.elongation_at_break);
}

TEST(Calibration, WithoutShockDataOnlyKIsCalibratedAndTheExponentsStay) {
  const MaterialProperties& al = *find_material("Al2017-T4");
  ASSERT_FALSE(al.hugoniot_slope_s);
  const CalibrationResult r = calibrate_material(al, quick_options());
  ASSERT_GE(r.steps.size(), 2u);
  for (const CalibrationStep& step : r.steps) {
    EXPECT_EQ(step.mie_n, 12.0);
    EXPECT_EQ(step.mie_m, 6.0);
  }
  EXPECT_FALSE(r.targets.s);
  EXPECT_TRUE(std::isnan(r.rms_deviation_m_per_s));
  EXPECT_LT(std::abs(r.steps.back().c0_m_per_s / al.bulk_sound_speed_m_per_s - 1),
            std::abs(r.steps.front().c0_m_per_s / al.bulk_sound_speed_m_per_s - 1));
}

TEST(Calibration, HugoniotMisfitWeighsEachDeviationByItsTolerance) {
  MaterialResponse targets;
  targets.c0_m_per_s = 5000;
  targets.s = 1.5;
  CalibrationOptions o;
  o.c0_tolerance = 0.03;
  o.s_tolerance = 0.07;
  EXPECT_DOUBLE_EQ(hugoniot_misfit({5000, 1.5, 0}, targets, o), 0.0);
  EXPECT_NEAR(hugoniot_misfit({5150, 1.5, 0}, targets, o), 1.0, 1e-12);    // c0 +3 %: at its tolerance
  EXPECT_NEAR(hugoniot_misfit({5000, 1.395, 0}, targets, o), 1.0, 1e-12);  // s -7 %
  EXPECT_NEAR(hugoniot_misfit({5150, 1.395, 0}, targets, o), std::sqrt(2.0), 1e-12);
  targets.s.reset();  // c0 only
  EXPECT_NEAR(hugoniot_misfit({4850, 9.0, 0}, targets, o), 1.0, 1e-12);
}

TEST(Calibration, RejectsBadOptions) {
  const MaterialProperties& al = *find_material("Al6061-T6");
  CalibrationOptions o = quick_options();
  o.spacing_m = 0;
  EXPECT_THROW(calibrate_material(al, o), std::invalid_argument);
  o = quick_options();
  o.up_m_per_s = {1000};
  EXPECT_THROW(calibrate_material(al, o), std::invalid_argument);
  o = quick_options();
  o.exponent_sums = {};
  EXPECT_THROW(calibrate_material(al, o), std::invalid_argument);
  o.exponent_sums = {1.0};
  EXPECT_THROW(calibrate_material(al, o), std::invalid_argument);
  o = quick_options();
  o.s_tolerance = 0;
  EXPECT_THROW(calibrate_material(al, o), std::invalid_argument);
}

TEST(Calibration, TargetsComeFromTheMaterialsProperties) {
  const MaterialProperties& al = *find_material("Al6061-T6");
  const MaterialResponse t = calibration_targets(al);
  EXPECT_EQ(*t.c0_m_per_s, al.bulk_sound_speed_m_per_s);
  EXPECT_EQ(*t.s, *al.hugoniot_slope_s);
  EXPECT_EQ(*t.yield_stress_Pa, al.yield_strength_Pa);
  EXPECT_EQ(*t.tensile_strength_Pa, *al.ultimate_tensile_strength_Pa);
  // No measured spall strength is known: Grady's energy limit from the same properties.
  ASSERT_TRUE(t.spall_strength_Pa);
  EXPECT_EQ(*t.spall_strength_Pa, grady_spall_strength_Pa(al));
}

}  // namespace
}  // namespace hvisim
