// The pair interactions: forces are -dU/dr, and both branches meet at r0 with zero force.
#include "dem/interactions.hpp"
#include "dem/time_step.hpp"

#include <gtest/gtest.h>
#include <cmath>

namespace hvisim {
namespace {

constexpr double kR0 = 2e-4;
constexpr double kK = 1.6e7;
const double kSigma = kR0 / std::pow(2.0, 1.0 / 6.0);
const double kEps = kK * kR0 * kR0 / 72.0;

double lj_energy(double r) { return lj_repulsion(r * r, kEps, kSigma * kSigma).energy_J; }
double lj_force(double r) { return lj_repulsion(r * r, kEps, kSigma * kSigma).force_over_r * r; }

TEST(Interactions, LjForceIsMinusTheDerivativeOfItsEnergy) {
  for (double x : {0.6, 0.75, 0.9, 0.99}) {
    const double r = x * kR0, h = 1e-6 * kR0;
    const double numeric = -(lj_energy(r + h) - lj_energy(r - h)) / (2 * h);
    EXPECT_NEAR(lj_force(r), numeric, 1e-6 * std::abs(numeric) + 1e-9 * kK * kR0) << "r/r0 = " << x;
  }
}

TEST(Interactions, HookeForceIsMinusTheDerivativeOfItsEnergy) {
  for (double x : {1.0001, 1.01, 1.04}) {
    const double r = x * kR0, h = 1e-7 * kR0;
    const double numeric =
        -(hooke_tension(r + h, kR0, kK).energy_J - hooke_tension(r - h, kR0, kK).energy_J) / (2 * h);
    EXPECT_NEAR(hooke_tension(r, kR0, kK).force_over_r * r, numeric, 1e-6 * std::abs(numeric));
  }
}

TEST(Interactions, BranchesMeetAtR0WithZeroForceEnergyAndEqualStiffness) {
  EXPECT_NEAR(lj_energy(kR0), 0.0, 1e-12 * kEps);
  EXPECT_NEAR(lj_force(kR0), 0.0, 1e-9 * kK * kR0);
  EXPECT_EQ(hooke_tension(kR0, kR0, kK).energy_J, 0.0);
  // epsilon = k r0^2 / 72 makes U_LJ''(r0) = k: no kink in the force slope.
  EXPECT_NEAR(lj_curvature_N_per_m(kR0, kEps, kSigma), kK, 1e-9 * kK);
}

TEST(Interactions, LjCurvatureIsTheSecondDerivative) {
  const double r = 0.8 * kR0, h = 1e-5 * kR0;
  const double numeric = (lj_energy(r + h) - 2 * lj_energy(r) + lj_energy(r - h)) / (h * h);
  EXPECT_NEAR(lj_curvature_N_per_m(r, kEps, kSigma), numeric, 1e-4 * numeric);
}

TEST(TimeStep, ClosestApproachConvertsTheCollisionEnergyIntoLjEnergy) {
  InteractionTable t;
  t.material_count = 1;
  t.r0_m = kR0;
  t.sigma_m = kSigma;
  t.epsilon_J = {kEps};
  t.stiffness_N_per_m = {kK};
  t.failure_length_m = {1.05 * kR0};
  t.mass_kg = {1.5e-8};
  const double v = 6700;
  const double r_min = closest_approach_m(t, 0, 0, v);
  EXPECT_LT(r_min, kR0);
  EXPECT_NEAR(lj_energy(r_min), 0.5 * (0.5 * 1.5e-8) * v * v, 1e-9 * lj_energy(r_min));
  const TimeStepChoice c = choose_time_step(t, v, 0.05, 0.01);
  EXPECT_DOUBLE_EQ(c.dt_s, std::min(c.stiffness_limit_s, c.kinematic_limit_s));
  EXPECT_DOUBLE_EQ(c.kinematic_limit_s, 0.01 * kR0 / v);
  EXPECT_NEAR(c.stiffness_limit_s, 0.05 * std::sqrt(1.5e-8 / c.max_stiffness_N_per_m), 1e-20);
  EXPECT_GT(c.max_stiffness_N_per_m, 10 * kK);
}

}  // namespace
}  // namespace hvisim
