// Virtual experiment 1 of the calibration (docs/materials.md): the elastic response
// of the particle lattice to a small homogeneous strain.
//
// Every site of a perfect FCC or ideal HCP lattice sees the same 12 neighbours, so
// the stress of the homogeneously strained lattice is the virial of one site:
//   sigma_ab = -(1 / V_site) * 1/2 * sum_n (F(r_n) / r_n) d_n,a d_n,b     (tension > 0)
// with d_n the strained vector to neighbour n, F > 0 repulsive, and V_site the
// strained volume per site. The pair force is the engine's own (interactions.hpp):
// LJ repulsion below r0, the intact Hooke bond above it. Stiffnesses come from
// central differences of the stress over +-strain (Voigt notation, engineering
// shear strains).
#pragma once

#include "materials/model_parameters.hpp"
#include "scenario/scenario.hpp"

#include <array>

namespace hvisim {

struct LatticeElasticity {
  std::array<std::array<double, 6>, 6> stiffness_Pa{};  // C_IJ, Voigt order xx yy zz yz xz xy
  double bulk_modulus_Pa = 0;                           // Voigt average (C11+C22+C33 + 2(C12+C13+C23)) / 9
  double shear_modulus_Pa = 0;            // Voigt average (C11+C22+C33 - (C12+C13+C23) + 3(C44+C55+C66)) / 15
  double poisson_ratio = 0;               // (3K - 2G) / (2 (3K + G)) of the Voigt averages
  double density_kg_per_m3 = 0;           // m / V_site
  double bulk_sound_speed_m_per_s = 0;    // sqrt(K / rho)
  double longitudinal_speed_m_per_s = 0;  // sqrt(C33 / rho): a plane wave along z (uniaxial strain)
  // Under compression: K' = dK/dP at P = 0 from the pressure of the compressed lattice,
  // and the Hugoniot slope it implies, s ~ (K' + 1) / 4 (a shock physicist's estimate).
  double pressure_derivative_compression = 0;
  double hugoniot_slope_estimate = 0;
};

// Measures the lattice of `model` (r0, k, epsilon, sigma, m) with strains of +-strain.
LatticeElasticity measure_lattice_elasticity(const ParticleModel& model, LatticeType lattice,
                                             double strain = 1e-6);

// Pressure (compression > 0) of the lattice compressed homogeneously to volume
// ratio V / V0 = volume_ratio.
double lattice_pressure_Pa(const ParticleModel& model, LatticeType lattice, double volume_ratio);

}  // namespace hvisim
