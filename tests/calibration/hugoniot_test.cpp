// Virtual experiment 2: the Hugoniot of the particle model from symmetric flyer-plate
// impacts, on the small domain (about 23 000 particles, under a second per impact).
#include "calibration/hugoniot.hpp"

#include "calibration/lattice_elasticity.hpp"

#include "../support/invalid_argument_message.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <limits>
#include <string>

namespace hvisim {
namespace {

ParticleModel al6061() {
  ModelSpec spec;
  spec.parameters = ParameterSource::derived;  // the derivation itself
  spec.spacing_m = 2e-4;
  return derive_particle_model(*find_material("Al6061-T6"), spec);
}

using testing::invalid_argument_message;

TEST(Hugoniot, IsTheSameAtTwoSpacingsAFactorTwoApart) {
  // Virtual experiment 6, resolution independence: the derivation scales k ~ r0,
  // m ~ r0^3 and epsilon ~ r0^3 with the strains fixed, and the domain is given in r0,
  // so the impact is the same in units of r0 and r0 / c: Us must agree to rounding
  // (the time step and the sampling scale with r0 too).
  ModelSpec coarse, fine;
  coarse.spacing_m = 2e-4;
  fine.spacing_m = 1e-4;
  const MaterialProperties& al = *find_material("Al6061-T6");
  const HugoniotPoint a = measure_hugoniot_point(derive_particle_model(al, coarse), LatticeType::fcc, 2000.0,
                                                 small_hugoniot_domain());
  const HugoniotPoint b = measure_hugoniot_point(derive_particle_model(al, fine), LatticeType::fcc, 2000.0,
                                                 small_hugoniot_domain());
  EXPECT_EQ(a.particles, b.particles);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_NEAR(a.us_m_per_s, b.us_m_per_s, 1e-6 * a.us_m_per_s);
  EXPECT_NEAR(a.us_momentum_m_per_s, b.us_momentum_m_per_s, 1e-6 * a.us_momentum_m_per_s);
  EXPECT_NEAR(a.dt_s, 2 * b.dt_s, 1e-12 * a.dt_s);
}

TEST(Hugoniot, WeakShockTravelsAtTheLatticeLongitudinalSpeed) {
  // At up = 50 m/s the shock is nearly acoustic: Us -> sqrt(C33 / rho) = sqrt(3/2) c0
  // (6418 m/s for FCC along [001]). Tolerance 3 %: the nonlinear shift s up is about
  // 2 * 50 m/s = 1.6 %, the fit's standard error about 0.2 %, and the front crosses only
  // 7 layers of the small domain (its interpolated position errs by ~0.05 r0 of 5 r0).
  const ParticleModel m = al6061();
  const double c_long = measure_lattice_elasticity(m, LatticeType::fcc).longitudinal_speed_m_per_s;
  const HugoniotPoint p = measure_hugoniot_point(m, LatticeType::fcc, 50.0, small_hugoniot_domain());
  EXPECT_NEAR(p.us_m_per_s, c_long, 0.03 * c_long);
  EXPECT_NEAR(p.us_momentum_m_per_s, c_long, 0.03 * c_long);
  EXPECT_GE(p.samples, 10);
  // The symmetry of the impact: the shocked column moves at v_impact / 2.
  EXPECT_NEAR(p.measured_up_m_per_s, 50.0, 0.1 * 50.0);
  EXPECT_LT(p.energy_relative_drift, 1e-4);
}

TEST(Hugoniot, ShockSpeedRisesWithUpAndTheSlopeIsFarAboveAluminiums) {
  // The 12-6 branch has K' = 8 under homogeneous compression, so s ~ (K' + 1) / 4 = 2.25
  // (docs/materials.md), where aluminium has s = 1.34 to 1.4. Measured here: s = 1.65
  // (1.78 at the default size over 0.5 to 5 km/s). The bound s > 1.5 is loose, since
  // the small domain's front runs only 5 r0, but fails for an aluminium-like slope.
  const ParticleModel m = al6061();
  const Hugoniot h = measure_hugoniot(m, LatticeType::fcc, {1000.0, 2500.0, 4000.0}, small_hugoniot_domain());
  ASSERT_EQ(h.points.size(), 3u);
  for (std::size_t i = 1; i < h.points.size(); ++i)
    EXPECT_GT(h.points[i].us_m_per_s, h.points[i - 1].us_m_per_s + 1000.0);
  EXPECT_GT(h.fit.s, 1.5);
  EXPECT_LT(h.fit.s, 3.0);
  // Intercept near the longitudinal speed (the fit extrapolates from 1 km/s).
  EXPECT_NEAR(h.fit.c0_m_per_s, h.longitudinal_speed_m_per_s, 0.2 * h.longitudinal_speed_m_per_s);
  for (const HugoniotPoint& p : h.points) {
    EXPECT_NEAR(p.density_ratio, p.us_m_per_s / (p.us_m_per_s - p.up_m_per_s), 1e-12);
    EXPECT_NEAR(p.pressure_Pa, h.density_kg_per_m3 * p.us_m_per_s * p.up_m_per_s, 1e-9 * p.pressure_Pa);
    EXPECT_LT(p.energy_relative_drift, 1e-4);
  }
}

TEST(Hugoniot, LinearFitRecoversAnExactLine) {
  std::vector<HugoniotPoint> points;
  for (double up : {500.0, 1500.0, 4000.0}) {
    HugoniotPoint p;
    p.up_m_per_s = up;
    p.us_m_per_s = 5000.0 + 1.5 * up;
    points.push_back(p);
  }
  const HugoniotFit fit = fit_linear_hugoniot(points);
  EXPECT_NEAR(fit.c0_m_per_s, 5000.0, 1e-9);
  EXPECT_NEAR(fit.s, 1.5, 1e-12);
  EXPECT_NEAR(fit.rms_residual_m_per_s, 0.0, 1e-9);
  points.resize(1);
  EXPECT_THROW(fit_linear_hugoniot(points), std::invalid_argument);
}

TEST(Hugoniot, RejectsBadParticleSpeedsAndTooSmallADomain) {
  const ParticleModel m = al6061();
  const HugoniotDomain small = small_hugoniot_domain();
  for (double up : {0.0, -100.0, std::numeric_limits<double>::quiet_NaN()}) {
    const std::string message =
        invalid_argument_message([&] { measure_hugoniot_point(m, LatticeType::fcc, up, small); });
    EXPECT_NE(message.find("particle speed up must be positive"), std::string::npos) << message;
  }
  HugoniotDomain narrow = small;
  narrow.width_over_r0 = 12;  // the lateral release reaches the front within 2.6 r0
  const std::string message =
      invalid_argument_message([&] { measure_hugoniot_point(m, LatticeType::fcc, 1000.0, narrow); });
  EXPECT_NE(message.find("domain is too small"), std::string::npos) << message;
  EXPECT_NE(message.find("lateral release"), std::string::npos) << message;
  HugoniotDomain thin = small;
  thin.target_thickness_over_r0 = 4;
  EXPECT_THROW(measure_hugoniot_point(m, LatticeType::fcc, 1000.0, thin), std::invalid_argument);
  EXPECT_THROW(measure_hugoniot(m, LatticeType::fcc, {1000.0}, small), std::invalid_argument);
  EXPECT_THROW(measure_hugoniot(m, LatticeType::fcc, {1000.0, -1.0}, small), std::invalid_argument);
}

}  // namespace
}  // namespace hvisim
