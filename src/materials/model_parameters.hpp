// From material properties to the parameters of the Watson-Steinhauser particle model.
//
// This is the one place where k, epsilon, sigma, the particle mass and the failure
// strain are set. Calibrated parameter sets (a later step) replace derive_particle_model()
// without touching the engine. Equations and their provenance: docs/model.md.
#pragma once

#include "materials/materials.hpp"
#include "scenario/scenario.hpp"

#include <string>

namespace hvisim {

// Interim default failure strain [ours]. The spall-strength route
// (eps_b = sigma_spall / 3K ~ 0.5 %) pulverises the whole plate in a
// strength-free lattice; 5 % keeps the plate whole outside the impact zone.
inline constexpr double kDefaultFailureStrain = 0.05;

// 2^(1/6): ratio of the LJ minimum r0 to sigma.
inline constexpr double kLjMinimumOverSigma = 1.122462048309373;

struct ParticleModel {
  std::string material;            // canonical material name
  double spacing_m = 0.0;          // r0: nearest-neighbour distance, LJ minimum, bond rest length
  double mass_kg = 0.0;            // m = rho V_cell
  double stiffness_N_per_m = 0.0;  // k of the Hooke bond
  double epsilon_J = 0.0;          // LJ well depth
  double sigma_m = 0.0;            // LJ length, r0 / 2^(1/6)
  double failure_strain = 0.0;     // bond breaks when (r - r0) / r0 > failure_strain

  double failure_length_m() const { return spacing_m * (1.0 + failure_strain); }
};

// Volume per particle of the lattice with nearest-neighbour distance r0:
// r0^3 / sqrt(2) for FCC and ideal HCP (both close-packed).
double lattice_volume_per_particle_m3(LatticeType lattice, double spacing_m);

// Derivation [ours, docs/model.md section 3]:
//   m   = rho r0^3 / sqrt(2)
//   K   = rho c0^2,  k = 3 r0 K / (2 sqrt 2)           (NN central-force FCC: K = 2 sqrt2 k / (3 r0))
//   eps = k r0^2 / 72                                   (U_LJ''(r0) = 72 eps / r0^2 = k: no kink at r0)
//   sigma = r0 / 2^(1/6)
//   eps_b = kDefaultFailureStrain
// then every override of the scenario's [model] table replaces its derived value.
ParticleModel derive_particle_model(const MaterialProperties& material, const ModelSpec& model);

}  // namespace hvisim
