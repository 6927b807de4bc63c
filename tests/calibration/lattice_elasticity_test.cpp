// Virtual experiment 1: the lattice's elastic constants against the analytic ones of a
// nearest-neighbour central-force lattice, and K' against an energy route.
#include "calibration/lattice_elasticity.hpp"

#include "dem/interactions.hpp"

#include <gtest/gtest.h>
#include <cmath>

namespace hvisim {
namespace {

// Relative tolerance of the stiffnesses. U''' jumps at r0 (Hooke above, LJ below), so a
// central difference over +-strain errs by about r0 |U'''_LJ| / (2 U'') * strain, ~26
// times the probe strain of 1e-6.
constexpr double kTol = 1e-4;

ParticleModel al6061_at(double spacing_m) {
  ModelSpec spec;
  spec.parameters = ParameterSource::derived;  // the derivation itself
  spec.spacing_m = spacing_m;
  return derive_particle_model(*find_material("Al6061-T6"), spec);
}

TEST(LatticeElasticity, FccHasTheCubicConstantsOfNearestNeighbourSprings) {
  // Springs k between nearest neighbours of an FCC lattice of cubic constant a = sqrt2 r0:
  // C11 = 2k/a, C12 = C44 = k/a (the Cauchy relation of central forces). The LJ branch
  // has U'' = k at r0 too, so the small-strain constants are the springs'.
  const ParticleModel m = al6061_at(1e-4);
  const LatticeElasticity e = measure_lattice_elasticity(m, LatticeType::fcc);
  const double a = std::sqrt(2.0) * m.spacing_m, k = m.stiffness_N_per_m;
  const auto& C = e.stiffness_Pa;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(C[i][i], 2 * k / a, kTol * 2 * k / a);
    EXPECT_NEAR(C[i + 3][i + 3], k / a, kTol * k / a);
    for (int j = 0; j < 3; ++j) {
      if (j != i) {
        EXPECT_NEAR(C[i][j], k / a, kTol * k / a);
      }
    }
  }
  for (int i = 0; i < 6; ++i) {  // no coupling between normal and shear strains in cubic axes
    for (int j = 3; j < 6; ++j) {
      if (i != j) {
        EXPECT_NEAR(C[i][j], 0.0, kTol * k / a);
      }
    }
  }
  EXPECT_NEAR(e.poisson_ratio, 0.25, kTol);  // the Cauchy solid: real aluminium is near 0.33
}

TEST(LatticeElasticity, BulkModulusAndSoundSpeedAreTheMaterialsOnBothLattices) {
  // derive_particle_model sets k = 3 r0 K / (2 sqrt2) and m = rho r0^3 / sqrt2, so the
  // lattice must give back K = rho c0^2, rho and c0 at any spacing.
  const MaterialProperties& al = *find_material("Al6061-T6");
  for (double spacing : {1e-4, 2e-4})
    for (LatticeType lattice : {LatticeType::fcc, LatticeType::hcp}) {
      const LatticeElasticity e = measure_lattice_elasticity(al6061_at(spacing), lattice);
      EXPECT_NEAR(e.bulk_modulus_Pa, al.bulk_modulus_Pa(), kTol * al.bulk_modulus_Pa());
      EXPECT_NEAR(e.density_kg_per_m3, al.density_kg_per_m3, 1e-9 * al.density_kg_per_m3);
      EXPECT_NEAR(e.bulk_sound_speed_m_per_s, al.bulk_sound_speed_m_per_s,
                  kTol * al.bulk_sound_speed_m_per_s);
    }
}

TEST(LatticeElasticity, HcpIsTransverselyIsotropicAboutItsAxis) {
  const LatticeElasticity e = measure_lattice_elasticity(al6061_at(1e-4), LatticeType::hcp);
  const auto& C = e.stiffness_Pa;
  const double scale = C[0][0];
  EXPECT_NEAR(C[0][0], C[1][1], kTol * scale);
  EXPECT_NEAR(C[3][3], C[4][4], kTol * scale);
  EXPECT_NEAR(C[5][5], 0.5 * (C[0][0] - C[0][1]), kTol * scale);
}

TEST(LatticeElasticity, PressureDerivativeUnderCompressionMatchesTheEnergyRoute) {
  // Independent route: energy per site E(V) = 6 u(r), r = r0 (V/V0)^(1/3), with the LJ
  // energy of interactions.hpp; P = -dE/dV and K = -V dP/dV by finite differences.
  const ParticleModel m = al6061_at(1e-4);
  const double v0 = std::pow(m.spacing_m, 3) / std::sqrt(2.0);
  const auto energy = [&](double ratio) {
    const double r = m.spacing_m * std::cbrt(ratio);
    return 6.0 * lj_repulsion(r * r, m.epsilon_J, m.sigma_m * m.sigma_m).energy_J;
  };
  const auto pressure = [&](double ratio) {  // central difference of the energy, compressed side only
    const double d = 1e-6;
    return -(energy(ratio + d) - energy(ratio - d)) / (2 * d * v0);
  };
  for (double ratio : {0.99, 0.97, 0.9})
    EXPECT_NEAR(lattice_pressure_Pa(m, LatticeType::fcc, ratio), pressure(ratio), 1e-5 * pressure(ratio));
  const auto bulk = [&](double ratio) {
    const double d = 1e-4;
    return -ratio * (pressure(ratio + d) - pressure(ratio - d)) / (2 * d);
  };
  const double ratio = 0.99, d = 1e-3;
  const double k_prime = (bulk(ratio - d) - bulk(ratio + d)) / (pressure(ratio - d) - pressure(ratio + d));
  const LatticeElasticity e = measure_lattice_elasticity(m, LatticeType::fcc);
  // K' varies slowly with compression; at 1 % it is within a few per cent of its P = 0 value.
  EXPECT_NEAR(e.pressure_derivative_compression, k_prime, 0.05 * k_prime);
  // A nearest-neighbour lattice of a Mie (n-m) pair potential has K'0 = (n + m + 6) / 3:
  // 8 for 12-6, far stiffer under compression than aluminium (K' about 4.5, s about 1.4).
  // This is what a generalised (n-m) branch has to fix.
  EXPECT_NEAR(e.pressure_derivative_compression, 8.0, 0.01);
  EXPECT_NEAR(e.hugoniot_slope_estimate, 0.25 * (e.pressure_derivative_compression + 1), 1e-12);
}

TEST(LatticeElasticity, MieExponentsSetThePressureDerivativeAndKeepTheBulkModulus) {
  // K'0 = (n + m + 6) / 3 for any (n, m); epsilon = k r0^2 / (n m) keeps K = rho c0^2.
  for (auto [n, m] : {std::pair{7.0, 3.0}, std::pair{5.0, 2.0}, std::pair{9.0, 4.5}}) {
    const MaterialProperties& al = *find_material("Al6061-T6");
    ModelSpec spec;
    spec.parameters = ParameterSource::derived;  // the derivation itself
    spec.spacing_m = 1e-4;
    spec.mie_n = n;
    spec.mie_m = m;
    const ParticleModel model = derive_particle_model(al, spec);
    const LatticeElasticity e = measure_lattice_elasticity(model, LatticeType::fcc);
    EXPECT_NEAR(e.pressure_derivative_compression, (n + m + 6) / 3, 0.01) << n << "-" << m;
    EXPECT_NEAR(e.bulk_modulus_Pa, al.bulk_modulus_Pa(), 1e-4 * al.bulk_modulus_Pa());
  }
}

TEST(LatticeElasticity, RejectsAProbeStrainOutsideTheLinearRange) {
  EXPECT_THROW(measure_lattice_elasticity(al6061_at(1e-4), LatticeType::fcc, 0.0), std::invalid_argument);
  EXPECT_THROW(measure_lattice_elasticity(al6061_at(1e-4), LatticeType::fcc, 0.05), std::invalid_argument);
}

}  // namespace
}  // namespace hvisim
