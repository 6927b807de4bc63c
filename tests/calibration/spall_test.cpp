// The spall experiment: a brittle lattice fails in uniaxial strain where theory says
// (sigma = 3 K eps_f along [001]), and the pull-back measures it.
#include "calibration/spall.hpp"

#include "calibration/lattice_elasticity.hpp"
#include "materials/materials.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

namespace hvisim {
namespace {

ParticleModel brittle_al(double failure_strain) {
  ModelSpec spec;
  spec.parameters = ParameterSource::derived;  // the derivation itself
  spec.spacing_m = 1e-4;
  spec.failure_strain = failure_strain;
  return derive_particle_model(*find_material("Al6061-T6"), spec);
}

// Uniaxial strain along [001]: the 8 bonds with a z component stretch by half the
// axial strain, so a bond law that saturates or breaks at bond strain eps does so
// at eps_zz = 2 eps, where sigma_zz = C33 eps_zz = 1.5 K * 2 eps = 3 K eps.
// A smaller domain than the default (38,000 particles instead of 102,000): enough for
// the direct measure.
SpallOptions small(double impact_speed_m_per_s) {
  SpallOptions o;
  o.impact_speed_m_per_s = impact_speed_m_per_s;
  o.width_over_r0 = 52;
  o.flyer_thickness_over_r0 = 3;
  o.target_thickness_over_r0 = 7;
  return o;
}

double three_k(const ParticleModel& m) {
  return 3 * measure_lattice_elasticity(m, LatticeType::fcc).bulk_modulus_Pa;
}

TEST(Spall, BrittleLatticeSpallsAtThreeKTimesTheFailureStrain) {
  const ParticleModel m = brittle_al(0.05);
  const SpallOptions o = small(1500);  // impact pressure about 13 GPa, above the 11 GPa expected
  const SpallResult r = measure_spall(m, LatticeType::fcc, o);
  EXPECT_TRUE(r.spalled);
  EXPECT_GT(r.bonds_broken, 1000u);
  EXPECT_GT(r.impact_pressure_Pa, 3 * 0.05 * three_k(m) / 3);
  // Measured 10.4 GPa against 11.1: the dynamic lattice breaks slightly early. Within 15 %.
  EXPECT_NEAR(r.spall_strength_Pa, three_k(m) * 0.05, 0.15 * three_k(m) * 0.05);
}

TEST(Spall, DuctileLatticeSustainsThreeKTimesItsYieldStrain) {
  ModelSpec spec;
  spec.parameters = ParameterSource::derived;  // the derivation itself
  spec.spacing_m = 1e-4;
  spec.bond = BondModel::ductile;
  spec.yield_strain = 0.005;
  const ParticleModel m = derive_particle_model(*find_material("Al6061-T6"), spec);
  const SpallOptions o = small(1500);
  const SpallResult r = measure_spall(m, LatticeType::fcc, o);
  // The plastic plateau (no hardening here: UTS / 3K is below this yield strain) caps
  // the tension at about 3 K eps_y: measured +9 % at the default size, +21 % on this
  // small domain (the shocked lattice is disordered, so more of each bond's force
  // points along z than in the perfect lattice). Within 30 %, and above 3 K eps_y.
  EXPECT_NEAR(r.spall_strength_Pa, three_k(m) * 0.005, 0.3 * three_k(m) * 0.005);
  EXPECT_GT(r.spall_strength_Pa, 0.95 * three_k(m) * 0.005);
}

TEST(Spall, DeviatoricLatticeSpallsAtThreeKTimesItsCavitationStrainNotAtItsYield) {
  ModelSpec spec;
  spec.parameters = ParameterSource::derived;  // the derivation itself
  spec.spacing_m = 1e-4;
  spec.bond = BondModel::deviatoric;
  const ParticleModel m = derive_particle_model(*find_material("Al6061-T6"), spec);
  ASSERT_GT(m.cavitation_strain, 4 * m.yield_strain);
  const SpallOptions o = small(1500);
  const SpallResult r = measure_spall(m, LatticeType::fcc, o);
  // Uniaxial strain keeps raising the yield line (docs/model.md section 2c), so the
  // tension grows past 3 K eps_y, which caps the ductile lattice, until the bonds
  // reach the cavitation strain: sigma_zz = 3 K eps_c. Within 20 %.
  EXPECT_TRUE(r.spalled);
  EXPECT_NEAR(r.spall_strength_Pa, three_k(m) * m.cavitation_strain, 0.2 * three_k(m) * m.cavitation_strain);
  EXPECT_GT(r.spall_strength_Pa, 3 * three_k(m) * m.yield_strain);
}

TEST(Spall, ACavitationTimeRaisesTheSpallStrengthTheMoreTheShorterThePulse) {
  // With a cavitation time tau the bonds break once their damage integral reaches it
  // (docs/model.md section 2c). Without it the lattice spalls near 3 K eps_c at any
  // spacing (previous test); with it the tension is sustained longer, and more so the
  // shorter the pulse. The pulse scales with r0 (flyer 3 r0), tau does not: r0 = 0.1 mm
  // and 0.4 mm give pulses a factor 4 apart. For a tension rising at a rate set by the
  // pulse, the overstress goes as (tau / pulse)^(1 / (lambda + 1)) = 4^(1/3) = 1.59.
  const auto sustained = [](double spacing_m) {
    ModelSpec spec;
    spec.parameters = ParameterSource::derived;  // the derivation itself
    spec.spacing_m = spacing_m;
    spec.bond = BondModel::deviatoric;
    spec.cavitation_time_s = 10e-9;
    const ParticleModel m = derive_particle_model(*find_material("Al6061-T6"), spec);
    const SpallResult r = measure_spall(m, LatticeType::fcc, small(1500));
    EXPECT_TRUE(r.spalled) << spacing_m;
    return std::pair{r.spall_strength_Pa, three_k(m) * m.cavitation_strain};
  };
  const auto [short_Pa, sigma0_Pa] = sustained(1e-4);
  const auto [long_Pa, sigma0_long_Pa] = sustained(4e-4);
  std::fprintf(stderr, "sustained: %.3g GPa (0.3 mm flyer), %.3g GPa (1.2 mm), sigma0 %.3g GPa\n",
               short_Pa / 1e9, long_Pa / 1e9, sigma0_Pa / 1e9);
  EXPECT_NEAR(sigma0_long_Pa, sigma0_Pa, 1e-9 * sigma0_Pa);  // eps_c does not depend on r0
  EXPECT_GT(long_Pa, 1.3 * sigma0_Pa);
  EXPECT_GT(short_Pa, long_Pa);
  const double overstress_ratio = (short_Pa - sigma0_Pa) / (long_Pa - sigma0_Pa);
  EXPECT_GT(overstress_ratio, 1.2);
  EXPECT_LT(overstress_ratio, 2.5);
}

TEST(Spall, WeakImpactOnAStrongLatticeBreaksNothing) {
  // eps_f = 5 %: 3 K eps_f is about 11 GPa, more than a 300 m/s impact (2.6 GPa) can pull.
  const SpallOptions o = small(300);
  const SpallResult r = measure_spall(brittle_al(0.05), LatticeType::fcc, o);
  EXPECT_FALSE(r.spalled);
  EXPECT_EQ(r.bonds_broken, 0u);
  // The sustained tension is then only a lower bound, of the order of the impact pressure.
  EXPECT_GT(r.spall_strength_Pa, 0.5 * r.impact_pressure_Pa);
  EXPECT_LT(r.spall_strength_Pa, 3 * 0.05 * three_k(brittle_al(0.05)) / 3);
  // The free face moves at about the impact speed (symmetric impact: 2 up), then is pulled back.
  EXPECT_NEAR(r.peak_velocity_m_per_s, o.impact_speed_m_per_s, 0.1 * o.impact_speed_m_per_s);
  EXPECT_LT(r.pullback_minimum_m_per_s, 0.2 * r.peak_velocity_m_per_s);
}

TEST(Spall, RejectsBadOptionsWithAClearMessage) {
  const ParticleModel m = brittle_al(0.005);
  SpallOptions o;
  o.width_over_r0 = 40;
  try {
    measure_spall(m, LatticeType::fcc, o);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("too narrow"), std::string::npos) << e.what();
  }
  o = SpallOptions{};
  o.impact_speed_m_per_s = -1;
  EXPECT_THROW(measure_spall(m, LatticeType::fcc, o), std::invalid_argument);
  o = SpallOptions{};
  o.target_thickness_over_r0 = 3;
  EXPECT_THROW(measure_spall(m, LatticeType::fcc, o), std::invalid_argument);
}

}  // namespace
}  // namespace hvisim
