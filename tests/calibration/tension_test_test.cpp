// Virtual experiment 4: quasi-static tension of a small FCC bar of Al6061-T6 along
// [001], 6 x 6 x 12 r0 (9 x 9 columns, 891 particles), against the lattice's elastic
// constants, the homogeneous lattice's fracture and the ductile bond's yield.
#include "calibration/tension_test.hpp"

#include "calibration/lattice_elasticity.hpp"
#include "dem/interactions.hpp"

#include "../support/invalid_argument_message.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <string>

namespace hvisim {
namespace {

ParticleModel al6061(BondModel bond) {
  ModelSpec spec;
  spec.parameters = ParameterSource::derived;  // the derivation itself
  spec.spacing_m = 2e-4;
  spec.bond = bond;
  return derive_particle_model(*find_material("Al6061-T6"), spec);
}

// The test's specimen: smaller and faster than the defaults (N = 10 wave transits per
// percent: the drag difference between ends and middle is 15 MPa, 5 % of sigma_y).
TensionOptions small_bar() {
  TensionOptions o;
  o.width_r0 = 6;
  o.length_r0 = 12;
  o.transits_per_percent = 10;
  return o;
}

// Static relaxation of an infinite FCC bar of 9 x 9 columns under a small axial
// strain (all positions relaxed, periodic along z; computed outside this code):
// E / E_z = 0.954 with A0 as in tension_test.hpp, nu = 0.366. Its edge columns have
// fewer bonds and relax inwards.
constexpr double kBarModulusRatio = 0.954;
constexpr double kBarPoissonRatio = 0.366;

// Pair force F / r of the model (LJ below r0, Hooke above), as the engine has it.
double force_over_r(const ParticleModel& m, double r) {
  if (r < m.spacing_m) return lj_repulsion(r * r, m.epsilon_J, m.sigma_m * m.sigma_m).force_over_r;
  return hooke_tension(r, m.spacing_m, m.stiffness_N_per_m).force_over_r;
}

// Homogeneous FCC lattice under uniaxial stress along [001], axial stretch lz, lateral
// stretch lx: the xy bonds have length lx r0, the bonds with a z component
// r0 sqrt((lx^2 + lz^2) / 2). sigma_xx = 0 is (F/r)_xy + (F/r)_xz = 0 (bisection on lx),
// and the engineering stress is the force of the 4 crossing bonds per site over the
// area r0^2 of a site in a layer: sigma = -4 (F/r)_xz lz / (sqrt2 r0).
struct UniaxialState {
  double lateral_stretch = 1, bond_strain = 0, stress_Pa = 0;
};
UniaxialState uniaxial_stress_state(const ParticleModel& m, double lz) {
  const double r0 = m.spacing_m;
  const auto bond_length = [&](double lx) { return r0 * std::sqrt(0.5 * (lx * lx + lz * lz)); };
  const auto balance = [&](double lx) { return force_over_r(m, lx * r0) + force_over_r(m, bond_length(lx)); };
  double lo = 0.8, hi = 1.0;  // balance(lo) > 0 (repulsion wins), balance(hi) < 0
  for (int it = 0; it < 100; ++it) (balance(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  const double lx = 0.5 * (lo + hi), r = bond_length(lx);
  return {lx, r / r0 - 1, -4 * force_over_r(m, r) * lz / (std::sqrt(2.0) * r0)};
}

// Axial strain at which the bonds of the homogeneous bar reach the failure strain.
double homogeneous_break_strain(const ParticleModel& m) {
  double lo = 1.0, hi = 1.0 + 6 * m.failure_strain;
  for (int it = 0; it < 100; ++it)
    (uniaxial_stress_state(m, 0.5 * (lo + hi)).bond_strain < m.failure_strain ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi) - 1;
}

using testing::invalid_argument_message;

TEST(TensionTest, InitialSlopeIsTheLatticeModulusAlongTheCubeAxis) {
  const ParticleModel m = al6061(BondModel::brittle);
  const LatticeElasticity lattice = measure_lattice_elasticity(m, LatticeType::fcc);
  // Cubic NN springs, C11 = 2 C12: E along [001] = (C11 - C12)(C11 + 2 C12) / (C11 + C12) = K,
  // nu = C12 / (C11 + C12) = 1/3 (not the Voigt average's 1/4).
  const AxialElasticity axial = axial_elasticity_z(lattice.stiffness_Pa);
  EXPECT_NEAR(axial.youngs_modulus_Pa, lattice.bulk_modulus_Pa, 1e-4 * lattice.bulk_modulus_Pa);
  EXPECT_NEAR(axial.poisson_ratio, 1.0 / 3.0, 1e-4);

  TensionOptions o = small_bar();
  o.max_strain = 0.004;  // the elastic window only
  const TensionResult r = run_tension_test(m, LatticeType::fcc, o);
  EXPECT_EQ(r.lattice_youngs_modulus_Pa, axial.youngs_modulus_Pa);
  EXPECT_FALSE(r.broke);
  EXPECT_EQ(r.bonds_broken, 0u);
  // The dynamic bar against the static one: 2 %, for the start-up ringing in the fit
  // window and the drag's uneven strain [measured: +0.7 %]. The edge softening
  // (4.6 %) is the bar's, not an error of the lattice constants.
  EXPECT_NEAR(r.youngs_modulus_Pa, kBarModulusRatio * axial.youngs_modulus_Pa,
              0.02 * axial.youngs_modulus_Pa);
  EXPECT_NEAR(r.poisson_ratio, kBarPoissonRatio, 0.02);
  // The grips' route sees the same slope, shifted by the drag of the damping.
  EXPECT_GT(r.curve.back().grip_stress_Pa, r.curve.back().stress_Pa);
  EXPECT_LT(r.curve.back().grip_stress_Pa - r.curve.back().stress_Pa, 1.5 * r.damping_stress_Pa);
}

TEST(TensionTest, BrittleBarIsElasticToFailureAtTheBondFailureStrain) {
  const ParticleModel m = al6061(BondModel::brittle);
  const TensionResult r = run_tension_test(m, LatticeType::fcc, small_bar());
  ASSERT_TRUE(r.broke);
  EXPECT_TRUE(std::isnan(r.yield_stress_Pa));  // never below the 0.2 % offset line
  EXPECT_EQ(r.plastic_heat_J, 0.0);
  // Elastic to the peak: no bond has failed before it, and fracture is sudden.
  std::size_t peak = 0;
  while (r.curve[peak].stress_Pa < r.ultimate_tensile_strength_Pa) ++peak;
  EXPECT_EQ(r.curve[peak - 1].bonds_broken, 0u);
  EXPECT_LT(r.strain_at_break - r.strain_at_peak, 0.005);
  EXPECT_GT(r.bonds_broken, 0u);

  // The homogeneous lattice breaks at eps_zz = 0.1265 (bonds at eps_f = 5 %; the small-
  // strain relation eps_bond = eps_zz / 3 would say 0.15, but the lateral bonds stiffen
  // in compression and the contraction lags). The bar's edge bonds, which stretch more,
  // go first [measured: 0.118, 7 % early]: 10 % below, 2 % above.
  const double homogeneous = homogeneous_break_strain(m);
  EXPECT_NEAR(homogeneous, 0.1265, 0.001);
  EXPECT_GT(r.strain_at_peak, 0.90 * homogeneous);
  EXPECT_LT(r.strain_at_peak, 1.02 * homogeneous);
  // The peak stress is the homogeneous lattice's at that strain, less the edge
  // softening (4.6 % at small strain) [measured: -2.5 %]: within 6 %.
  const double expected = uniaxial_stress_state(m, 1 + r.strain_at_peak).stress_Pa;
  EXPECT_NEAR(r.ultimate_tensile_strength_Pa, expected, 0.06 * expected);
  // The curve stiffens (the same nonlinearity): the secant at the peak exceeds E.
  EXPECT_GT(r.ultimate_tensile_strength_Pa / r.strain_at_peak, 1.1 * r.youngs_modulus_Pa);
}

TEST(TensionTest, DuctileBarYieldsAtTheDerivedYieldStress) {
  const MaterialProperties& al = *find_material("Al6061-T6");
  const ParticleModel m = al6061(BondModel::ductile);
  const TensionResult r = run_tension_test(m, LatticeType::fcc, small_bar());
  // Along [001] the 8 load-bearing bonds stretch by eps_zz / 3 and E_z = K, so they
  // yield at sigma = 3 K yield_strain = sigma_y: the derivation's cube-axis argument is
  // this orientation. 5 %: the ends yield first, up to the drag difference (15 MPa,
  // damping_stress_Pa) early, and the edge columns carry their share unevenly
  // [measured: 275.7 MPa, -0.1 %].
  ASSERT_FALSE(std::isnan(r.yield_stress_Pa));
  EXPECT_LT(r.damping_stress_Pa, 0.06 * al.yield_strength_Pa);
  EXPECT_NEAR(r.yield_stress_Pa, al.yield_strength_Pa, 0.05 * al.yield_strength_Pa);
  EXPECT_NEAR(m.yield_strain * 3 * al.bulk_modulus_Pa(), al.yield_strength_Pa, 1e-9 * al.yield_strength_Pa);
  // A plateau: the bar flows near sigma_y (hardening h = 9e-4), far below the brittle
  // bar's 10 GPa, and dissipates heat.
  EXPECT_GE(r.ultimate_tensile_strength_Pa, r.yield_stress_Pa);
  EXPECT_LT(r.ultimate_tensile_strength_Pa, 1.2 * al.yield_strength_Pa);
  EXPECT_GT(r.plastic_heat_J, 0.0);
  // It breaks (bonds fail at eps_f = 17 %), later than the brittle bar, which breaks
  // before the homogeneous lattice's 12.65 % (previous test).
  EXPECT_TRUE(r.broke);
  EXPECT_GT(r.bonds_broken, 0u);
  EXPECT_GT(r.strain_at_break, homogeneous_break_strain(al6061(BondModel::brittle)));
}

TEST(TensionTest, DeviatoricBarYieldsNearTheYieldStressFarBelowItsCavitationStress) {
  const MaterialProperties& al = *find_material("Al6061-T6");
  const ParticleModel m = al6061(BondModel::deviatoric);
  TensionOptions o = small_bar();
  o.max_strain = 0.03;  // well past yield (about 0.4 %); the scalar slot loop makes the full test slow
  const TensionResult r = run_tension_test(m, LatticeType::fcc, o);
  // The inclined bonds flow longer and the lateral ones, compressed by the
  // contraction, flow shorter (docs/model.md section 2c): the bar's mean stretch
  // stays small and it yields where the ductile bar does, within 15 %, though its
  // bonds only break in hydrostatic tension at 3 K eps_c = 1.2 GPa [measured: yield
  // 257 MPa, -7 %; 295 MPa at 3 % strain].
  ASSERT_FALSE(std::isnan(r.yield_stress_Pa));
  EXPECT_NEAR(r.yield_stress_Pa, al.yield_strength_Pa, 0.15 * al.yield_strength_Pa);
  EXPECT_LT(r.ultimate_tensile_strength_Pa, 0.5 * m.cavitation_strain * 3 * al.bulk_modulus_Pa());
  EXPECT_GT(r.plastic_heat_J, 0.0);
  EXPECT_FALSE(r.broke);  // nothing cavitates in uniaxial stress
}

TEST(TensionTest, BadOptionsThrowWithTheOptionNamed) {
  const ParticleModel m = al6061(BondModel::brittle);
  const auto message = [&](auto change) {
    TensionOptions o;
    change(o);
    return invalid_argument_message([&] { run_tension_test(m, LatticeType::fcc, o); });
  };
  EXPECT_NE(message([](TensionOptions& o) { o.width_r0 = 0; }).find("width_r0 = 0"), std::string::npos);
  EXPECT_NE(message([](TensionOptions& o) { o.length_r0 = -3; }).find("length_r0"), std::string::npos);
  EXPECT_NE(message([](TensionOptions& o) { o.grip_layers = 0; }).find("grip_layers"), std::string::npos);
  EXPECT_NE(message([](TensionOptions& o) { o.transits_per_percent = 0.5; }).find("quasi-static"),
            std::string::npos);
  EXPECT_NE(message([](TensionOptions& o) { o.max_strain = std::nan(""); }).find("max_strain"),
            std::string::npos);
  EXPECT_NE(message([](TensionOptions& o) { o.break_fraction = 1.5; }).find("break_fraction"),
            std::string::npos);
  EXPECT_NE(message([](TensionOptions& o) { o.fit_strain_min = 0.01; }).find("fit_strain_min"),
            std::string::npos);
  EXPECT_NE(message([](TensionOptions& o) { o.dt_safety = 1; }).find("dt_safety"), std::string::npos);
  ParticleModel no_failure = m;
  no_failure.failure_strain = 0;
  EXPECT_NE(invalid_argument_message([&] {
              run_tension_test(no_failure, LatticeType::fcc, TensionOptions{});
            }).find("failure_strain"),
            std::string::npos);
}

}  // namespace
}  // namespace hvisim
