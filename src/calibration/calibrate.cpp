#include "calibration/calibrate.hpp"

#include "calibration/hardening_search.hpp"
#include "dem/interactions.hpp"
#include "materials/spall_strength.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hvisim {
namespace {

// The shock-speed fit a calibration matches: the momentum route, which goes with
// the interface pressure P = rho0 Us up (hugoniot.hpp); the up / 2 crossing where a
// point has no momentum estimate.
HugoniotFit shock_fit(const Hugoniot& h) {
  const HugoniotFit& m = h.momentum_fit;
  return std::isfinite(m.c0_m_per_s) && std::isfinite(m.s) ? m : h.fit;
}

// n = 2 m with n + m = q [ours: the 12-6 ratio], epsilon = k r0^2 / (n m).
ParticleModel with_exponents(ParticleModel model, double q, double stiffness_N_per_m) {
  model.mie_n = 2.0 * q / 3.0;
  model.mie_m = q / 3.0;
  model.stiffness_N_per_m = stiffness_N_per_m;
  const double r0 = model.spacing_m;
  model.epsilon_J = stiffness_N_per_m * r0 * r0 / (model.mie_n * model.mie_m);
  model.sigma_m = mie_sigma_m(r0, model.mie_n, model.mie_m);
  return model;
}

// The model's own speed c_k = r0 sqrt(k / m), the unit of the rescaling.
double model_speed_m_per_s(const ParticleModel& m, double stiffness_N_per_m) {
  return m.spacing_m * std::sqrt(stiffness_N_per_m / m.mass_kg);
}

// The shock speed of each point by the route shock_fit uses.
std::vector<double> fitted_us(const Hugoniot& h) {
  const bool momentum = std::isfinite(h.momentum_fit.c0_m_per_s) && std::isfinite(h.momentum_fit.s);
  std::vector<double> us;
  for (const HugoniotPoint& p : h.points) us.push_back(momentum ? p.us_momentum_m_per_s : p.us_m_per_s);
  return us;
}

// F(x) by linear interpolation in (x_i, y_i) (x ascending), linear extrapolation
// from the end segments.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  std::size_t k = 1;
  while (k + 1 < x.size() && at > x[k]) ++k;
  return y[k - 1] + (y[k] - y[k - 1]) * (at - x[k - 1]) / (x[k] - x[k - 1]);
}

// The rms deviation of Us (by the route of shock_fit) from the line c0 + s up.
double line_rms_m_per_s(const std::vector<HugoniotPoint>& points, const std::vector<double>& us, double c0,
                        double s) {
  double sum = 0;
  for (std::size_t i = 0; i < us.size(); ++i) sum += std::pow(us[i] - (c0 + s * points[i].up_m_per_s), 2);
  return std::sqrt(sum / static_cast<double>(us.size()));
}

// The misfit and rms of Us values at the points' particle speeds.
struct Deviation {
  double misfit = 0;
  double rms_m_per_s = 0;
};

Deviation deviation_of(const std::vector<HugoniotPoint>& points, const std::vector<double>& us,
                       const MaterialResponse& targets, const CalibrationOptions& options) {
  std::vector<HugoniotPoint> line = points;
  for (std::size_t i = 0; i < line.size(); ++i) line[i].us_m_per_s = us[i];
  return {hugoniot_misfit(fit_linear_hugoniot(line), targets, options),
          line_rms_m_per_s(points, us, *targets.c0_m_per_s, targets.s.value_or(0.0))};
}

struct Rescaled {
  double stiffness_N_per_m = 0;
  Deviation deviation;
};

// The k whose rescaled Hugoniot of one sweep has the smallest misfit (golden section
// over k0 / 1.5625 .. 1.5625 k0 [ours: the rescaled speeds up / c_k then stay within
// 25 % of the measured range, where the extrapolation of F is still sound; the
// refinement sweeps go further if needed]).
Rescaled best_rescaling(const ParticleModel& model, const Hugoniot& h, double k0,
                        const MaterialResponse& targets, const CalibrationOptions& options) {
  const double c_k0 = model_speed_m_per_s(model, k0);
  std::vector<double> x, y;
  const std::vector<double> us = fitted_us(h);
  for (std::size_t i = 0; i < h.points.size(); ++i) {
    x.push_back(h.points[i].up_m_per_s / c_k0);
    y.push_back(us[i] / c_k0);
  }
  const auto deviation = [&](double k) {
    const double c_k = model_speed_m_per_s(model, k);
    std::vector<double> predicted;
    for (const HugoniotPoint& p : h.points) predicted.push_back(c_k * interpolate(x, y, p.up_m_per_s / c_k));
    return deviation_of(h.points, predicted, targets, options);
  };
  double lo = std::log(k0 / 1.5625), hi = std::log(1.5625 * k0);
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 60; ++it) {
    const double a = hi - golden * (hi - lo), b = lo + golden * (hi - lo);
    if (deviation(std::exp(a)).misfit < deviation(std::exp(b)).misfit)
      hi = b;
    else
      lo = a;
  }
  const double k = std::exp(0.5 * (lo + hi));
  return {k, deviation(k)};
}

void check_options(const CalibrationOptions& o) {
  if (!(o.spacing_m > 0))
    throw std::invalid_argument(fmt::format("calibration spacing must be positive, not {} m", o.spacing_m));
  if (o.up_m_per_s.size() < 2)
    throw std::invalid_argument("a calibration needs at least two particle speeds up for the Hugoniot fit");
  if (o.exponent_sums.empty())
    throw std::invalid_argument("a calibration needs at least one candidate exponent sum q = n + m");
  if (!(o.c0_tolerance > 0) || !(o.s_tolerance > 0))
    throw std::invalid_argument(fmt::format("the Hugoniot tolerances must be positive, not c0 {} and s {}",
                                            o.c0_tolerance, o.s_tolerance));
  for (double q : o.exponent_sums)
    if (!(q > 1.5 && q <= 72))
      throw std::invalid_argument(fmt::format("exponent sum q = n + m = {} is outside (1.5, 72]", q));
}

// The model with the exponents and k of `m`, everything else derived again from the
// material by derive_particle_model: the ductile strains then follow the lattice's
// own K = 2 sqrt2 k / (3 r0) (model_parameters.hpp). A failure strain, if given,
// replaces the derived one (and the derived hardening follows it); a hardening, if
// given, replaces the derived one.
ParticleModel rederived(const MaterialProperties& material, const CalibrationOptions& o,
                        const ParticleModel& m, std::optional<double> failure_strain = std::nullopt,
                        std::optional<double> hardening = std::nullopt) {
  ModelSpec spec;
  spec.parameters = ParameterSource::derived;  // the calibration starts from the derivation
  spec.spacing_m = o.spacing_m;
  spec.lattice = o.lattice;
  spec.bond = o.bond;
  spec.stiffness_N_per_m = m.stiffness_N_per_m;
  spec.mie_n = m.mie_n;
  spec.mie_m = m.mie_m;
  spec.failure_strain = failure_strain;
  spec.hardening = hardening;
  return derive_particle_model(material, spec);
}

bool within(double measured, double target, double tolerance) {
  return std::abs(measured / target - 1) <= tolerance;
}

// A bar's strain at break within this of the elongation needs no rescaling of the
// failure strain [ours: the bar's break strain scatters by a few points, docs/materials.md].
constexpr double kBreakStrainTolerance = 0.1;

// The tension test with a note to the caller's progress line.
TensionResult run_tension(const ParticleModel& m, const CalibrationOptions& options) {
  TensionResult t = run_tension_test(m, options.lattice, options.tension);
  if (options.on_tension) options.on_tension(m, t);
  return t;
}

// Deviatoric bond: the hardening that gives the material's UTS
// (calibration/hardening_search.hpp), then one rescaling of the failure strain for the
// elongation, and the hardening again if that moved the UTS out of tolerance. Every
// run goes to r.strength_runs. The model and bar of the last run within tolerance of
// the UTS win (so the rescaled failure strain), else those of the run nearest it.
void fit_deviatoric_strength(const MaterialProperties& material, const CalibrationOptions& options,
                             CalibrationResult& r) {
  const double target = *material.ultimate_tensile_strength_Pa;
  const std::optional<double> elongation = material.elongation_at_break;
  const double slope = estimated_strength_slope_Pa(r.elasticity.bulk_modulus_Pa, elongation.value_or(0.1));
  ParticleModel m = r.model;
  TensionResult t = *r.tension;
  std::vector<HardeningRun> search;  // the runs at the present failure strain
  ParticleModel best_model = m;
  TensionResult best = t;
  const auto record = [&] {
    search.push_back({m.hardening, t.ultimate_tensile_strength_Pa});
    r.strength_runs.push_back(
        {m.hardening, m.failure_strain, t.ultimate_tensile_strength_Pa, t.strain_at_break});
    const double miss = std::abs(t.ultimate_tensile_strength_Pa - target);
    if (within(t.ultimate_tensile_strength_Pa, target, options.strength_tolerance) ||
        (!within(best.ultimate_tensile_strength_Pa, target, options.strength_tolerance) &&
         miss < std::abs(best.ultimate_tensile_strength_Pa - target))) {
      best_model = m;
      best = t;
    }
  };
  const auto softest = [&](double failure_strain) {
    return options.softest_hardening_margin * deviatoric_softest_hardening(m.yield_strain, failure_strain);
  };
  record();
  bool rescaled = false;
  for (int run = 1; run < options.max_strength_runs; ++run) {
    const bool strength_ok = within(t.ultimate_tensile_strength_Pa, target, options.strength_tolerance);
    const bool break_ok =
        !elongation || !t.broke || within(t.strain_at_break, *elongation, kBreakStrainTolerance);
    if (strength_ok && (break_ok || rescaled)) break;
    if (strength_ok) {
      // The failure strain, once, by target over measured [ours: the break strain grows
      // about linearly with it], the hardening kept within the bound it sets.
      rescaled = true;
      const double failure_strain = m.failure_strain * *elongation / t.strain_at_break;
      m = rederived(material, options, m, failure_strain, std::max(m.hardening, softest(failure_strain)));
      search.clear();
    } else {
      const double h = next_hardening(search, target, slope, softest(m.failure_strain), 1.0);
      if (h == m.hardening) break;  // at the bound: nothing left to try
      m = rederived(material, options, m, m.failure_strain, h);
    }
    t = run_tension(m, options);
    record();
  }
  r.model = best_model;
  r.tension = best;
}

// The tension test, then the spall test at an impact that pulls about twice the
// tension the model should sustain (3 K eps: eps_f brittle, eps_u ductile), so that
// it fails if its strength is what the lattice argument says.
void measure_strength(const MaterialProperties& material, const CalibrationOptions& options,
                      CalibrationResult& r) {
  ParticleModel& m = r.model;
  r.tension = run_tension(m, options);
  // Ductile: the bar's strain at break is not the bond's failure strain (the bar
  // contracts, necks, hardens). One rescaling of the bond's failure strain by
  // target / measured [ours: the break strain grows about linearly with it], the
  // hardening re-derived for it, and the test again. Not without hardening (no UTS
  // known): the bar then necks as soon as it yields, its break strain is set by the
  // neck and not by the bond, and a rescaled failure strain would only stretch the
  // neck further.
  const std::optional<double> elongation = material.elongation_at_break;
  if (m.bond == BondModel::deviatoric && material.ultimate_tensile_strength_Pa) {
    fit_deviatoric_strength(material, options, r);
  } else if (has_plastic_bonds(m.bond) && m.hardening > 0 && elongation && r.tension->broke &&
             !within(r.tension->strain_at_break, *elongation, kBreakStrainTolerance)) {
    m = rederived(material, options, m, m.failure_strain * *elongation / r.tension->strain_at_break);
    r.tension = run_tension(m, options);
  }
  r.measured.yield_stress_Pa = r.tension->yield_stress_Pa;
  r.measured.tensile_strength_Pa = r.tension->ultimate_tensile_strength_Pa;
  r.measured.failure_strain = r.tension->strain_at_break;
  const double k_lat = r.elasticity.bulk_modulus_Pa;
  // The bond strain at which the bond law stops carrying more: eps_f (brittle), the
  // end of the hardening branch, eps_y + h (eps_f - eps_y) / (1 + h) (ductile), or the
  // cavitation strain (deviatoric: uniaxial strain keeps raising its yield line).
  const double bond_strain =
      m.bond == BondModel::ductile
          ? m.yield_strain + m.hardening * (m.failure_strain - m.yield_strain) / (1 + m.hardening)
      : m.bond == BondModel::deviatoric ? m.cavitation_strain
                                        : m.failure_strain;
  const double expected_Pa = 3 * k_lat * bond_strain;
  SpallOptions spall = options.spall;
  const double impedance = r.elasticity.density_kg_per_m3 * r.elasticity.longitudinal_speed_m_per_s;
  spall.impact_speed_m_per_s =
      std::clamp(4 * expected_Pa / impedance, 200.0, 4000.0);  // 1/2 Z v = 2 expected
  r.spall = measure_spall(m, options.lattice, spall);
  r.measured.spall_strength_Pa = r.spall->spall_strength_Pa;
}

}  // namespace

double hugoniot_misfit(const HugoniotFit& fit, const MaterialResponse& targets,
                       const CalibrationOptions& options) {
  const double dc0 = (fit.c0_m_per_s / *targets.c0_m_per_s - 1) / options.c0_tolerance;
  const double ds = targets.s ? (fit.s / *targets.s - 1) / options.s_tolerance : 0.0;
  return std::hypot(dc0, ds);
}

HugoniotDomain calibration_hugoniot_domain() {
  HugoniotDomain d;
  d.width_over_r0 = 48;
  d.flyer_thickness_over_r0 = 8;
  d.target_thickness_over_r0 = 16;
  return d;
}

void use_quick_sizes(CalibrationOptions& o) {
  o.domain = small_hugoniot_domain();
  o.up_m_per_s = {1000, 2000, 3000};
  o.exponent_sums = {18, 12};
  o.refinement_sweeps = 2;
  o.tension.width_r0 = 6;
  o.tension.length_r0 = 12;
  o.tension.transits_per_percent = 10;
  o.spall.width_over_r0 = 52;
  o.spall.flyer_thickness_over_r0 = 3;
  o.spall.target_thickness_over_r0 = 7;
}

MaterialResponse calibration_targets(const MaterialProperties& material) {
  MaterialResponse t;
  t.c0_m_per_s = material.bulk_sound_speed_m_per_s;
  t.s = material.hugoniot_slope_s;
  t.bulk_modulus_Pa = material.bulk_modulus_Pa();
  t.yield_stress_Pa = material.yield_strength_Pa;
  t.tensile_strength_Pa = material.ultimate_tensile_strength_Pa;
  t.failure_strain = material.elongation_at_break;
  t.spall_strength_Pa = spall_strength_Pa(material);  // measured, or Grady's energy limit
  return t;
}

CalibrationResult calibrate_material(const MaterialProperties& material, const CalibrationOptions& options) {
  check_options(options);
  CalibrationResult result;
  result.lattice = options.lattice;
  result.targets = calibration_targets(material);
  const double c0_target = *result.targets.c0_m_per_s;
  const std::optional<double> s_target = result.targets.s;  // without shock data the exponents stay

  ModelSpec spec;
  spec.parameters = ParameterSource::derived;  // the calibration starts from the derivation
  spec.spacing_m = options.spacing_m;
  spec.lattice = options.lattice;
  spec.bond = options.bond;
  const ParticleModel derived = derive_particle_model(material, spec);

  const double k_derived = derived.stiffness_N_per_m;
  // The sweeps start where the weakest shocks would run at c0: they travel at the
  // lattice's longitudinal speed along the shock axis (docs/materials.md), which goes
  // as sqrt(k) and does not depend on the exponents (the curvature at r0 is k for
  // every n-m). From there the rescaling below reaches the best k of every candidate.
  const double c_long = measure_lattice_elasticity(derived, options.lattice).longitudinal_speed_m_per_s;
  const double k0 = k_derived * std::pow(c0_target / c_long, 2);
  // Without shock data: the papers' exponents, and the line Us = c0 (s = 0 is not
  // claimed: only c0 is fitted, at the lowest speed).
  const std::vector<double> candidates =
      s_target ? options.exponent_sums : std::vector<double>{derived.mie_n + derived.mie_m};
  const int sweeps = static_cast<int>(candidates.size()) + options.refinement_sweeps;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double best_q = candidates.front(), best_k = k0, best_misfit = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const ParticleModel trial = with_exponents(derived, candidates[c], k0);
    const Hugoniot h = measure_hugoniot(trial, options.lattice, options.up_m_per_s, options.domain);
    const HugoniotFit fit = shock_fit(h);
    Rescaled best;
    if (s_target) {
      best = best_rescaling(trial, h, k0, result.targets, options);
    } else {  // c0 ~ sqrt(k) at fixed exponents, from the fit's intercept
      best.stiffness_N_per_m = k0 * std::pow(c0_target / fit.c0_m_per_s, 2);
      best.deviation = {nan, nan};  // not predicted: the refinement sweeps measure it
    }
    result.steps.push_back({trial.mie_n, trial.mie_m, k0, fit.c0_m_per_s, fit.s, best.stiffness_N_per_m,
                            best.deviation.misfit, best.deviation.rms_m_per_s});
    if (options.on_sweep) options.on_sweep(result.steps.back(), static_cast<int>(c), sweeps);
    if (best.deviation.misfit < best_misfit || !s_target) {
      best_misfit = best.deviation.misfit;
      best_q = candidates[c];
      best_k = best.stiffness_N_per_m;
    }
  }
  // Refinement at the chosen exponents: sweep at k, rescale from that sweep, until k
  // moves by less than 2 % (at most refinement_sweeps sweeps); keep the measured sweep
  // of the smallest misfit.
  double k = best_k;
  result.hugoniot_misfit = std::numeric_limits<double>::infinity();
  ParticleModel model = with_exponents(derived, best_q, k);
  for (int r = 0; r < options.refinement_sweeps; ++r) {
    const ParticleModel trial = with_exponents(derived, best_q, k);
    const Hugoniot h = measure_hugoniot(trial, options.lattice, options.up_m_per_s, options.domain);
    const HugoniotFit fit = shock_fit(h);
    const double misfit = hugoniot_misfit(fit, result.targets, options);
    const double rms = s_target ? line_rms_m_per_s(h.points, fitted_us(h), c0_target, *s_target)
                                : std::abs(fit.c0_m_per_s - c0_target);
    const double next_k = s_target ? best_rescaling(trial, h, k, result.targets, options).stiffness_N_per_m
                                   : k * std::pow(c0_target / fit.c0_m_per_s, 2);
    result.steps.push_back({trial.mie_n, trial.mie_m, k, fit.c0_m_per_s, fit.s, next_k, misfit, rms});
    if (options.on_sweep)
      options.on_sweep(result.steps.back(), static_cast<int>(candidates.size()) + r, sweeps);
    if (misfit < result.hugoniot_misfit) {
      result.hugoniot_misfit = misfit;
      result.rms_deviation_m_per_s = s_target ? rms : nan;
      result.hugoniot = h;
      model = trial;
    }
    if (std::abs(next_k / k - 1) < 0.02) break;
    k = next_k;
  }

  result.model = model;
  result.stiffness_factor = model.stiffness_N_per_m / k_derived;
  result.elasticity = measure_lattice_elasticity(model, options.lattice);
  if (has_plastic_bonds(model.bond)) result.model = rederived(material, options, model);
  if (options.strength_tests) measure_strength(material, options, result);
  if (has_plastic_bonds(result.model.bond) && material.elongation_at_break)
    result.failure_strain_factor = result.model.failure_strain / *material.elongation_at_break;
  const HugoniotFit fit = shock_fit(result.hugoniot);
  result.measured.c0_m_per_s = fit.c0_m_per_s;
  result.measured.s = fit.s;
  result.measured.bulk_modulus_Pa = result.elasticity.bulk_modulus_Pa;
  return result;
}

}  // namespace hvisim
