// From material properties to the parameters of the Watson-Steinhauser particle model.
//
// This is the one place where k, epsilon, sigma, the exponents, the particle mass and
// the bond strains are set; a shipped calibrated set (calibrated_sets.hpp) enters
// here too, without touching the engine. Equations and their provenance: docs/model.md.
#pragma once

#include "materials/materials.hpp"
#include "materials/user_materials.hpp"
#include "scenario/scenario.hpp"

#include <span>
#include <string>

namespace hvisim {

// Interim default failure strain [ours]. The spall-strength route
// (eps_b = sigma_spall / 3K ~ 0.5 %) pulverises the whole plate in a
// strength-free lattice; 5 % keeps the plate whole outside the impact zone.
inline constexpr double kDefaultFailureStrain = 0.05;

// 2^(1/6): ratio of the LJ minimum r0 to sigma.
inline constexpr double kLjMinimumOverSigma = 1.122462048309373;

struct ParticleModel {
  std::string material;    // canonical material name
  double spacing_m = 0.0;  // r0: nearest-neighbour distance, minimum of the repulsion, bond rest length
  double mass_kg = 0.0;    // m = rho V_cell
  double stiffness_N_per_m = 0.0;  // k of the Hooke bond
  double epsilon_J = 0.0;          // well depth of the repulsive branch
  double sigma_m = 0.0;  // zero of the unshifted Mie potential: r0 (m/n)^(1/(n-m)); LJ: r0 / 2^(1/6)
  double mie_n = 12.0,
         mie_m = 6.0;  // repulsive exponents (docs/model.md: Mie branch); 12-6 is the papers' LJ
  BondModel bond = BondModel::brittle;
  double failure_strain = 0.0;     // bond breaks when (r - r0) / r0 > failure_strain
  double yield_strain = 0.0;       // ductile: yields when the elastic stretch exceeds yield_strain r0
  double hardening = 0.0;          // ductile: plastic slope as a fraction of k
  double cavitation_strain = 0.0;  // deviatoric: breaks when the elastic stretch exceeds cavitation_strain r0
  // Deviatoric: 0 breaks the bond at once; > 0 when its damage, the time integral of
  // ((e - e_c) / e_c)^cavitation_exponent, reaches cavitation_time_s (docs/model.md section 2c).
  double cavitation_time_s = 0.0;
  double cavitation_exponent = 2.0;
  bool from_calibrated_set = false;  // a calibrated set gave k and the exponents (else derived)

  double failure_length_m() const { return spacing_m * (1.0 + failure_strain); }
};

// Zero of the unshifted Mie (n, m) potential with its minimum at r0: r0 (m/n)^(1/(n-m)).
double mie_sigma_m(double r0_m, double n, double m);

// Volume per particle of the lattice with nearest-neighbour distance r0:
// r0^3 / sqrt(2) for FCC and ideal HCP (both close-packed).
double lattice_volume_per_particle_m3(LatticeType lattice, double spacing_m);

// Derivation [ours, docs/model.md section 3]:
//   m   = rho r0^3 / sqrt(2)
//   K   = rho c0^2,  k = 3 r0 K / (2 sqrt 2)           (NN central-force FCC: K = 2 sqrt2 k / (3 r0))
//   eps = k r0^2 / (n m)                                (U''(r0) = n m eps / r0^2 = k: no kink at r0;
//                                                        LJ 12-6: k r0^2 / 72)
//   eps_b = kDefaultFailureStrain (brittle)
// Ductile bond [ours, docs/model.md section 4], from the uniaxial-stress response
// of the lattice along a cube axis, where the bonds that carry the load stretch
// by a third of the axial strain, sigma = 3 K eps_bond:
//   yield_strain = sigma_y / (3 K),  eps_u = UTS / (3 K)  (UTS = sigma_y if unknown)
//   failure_strain = elongation at break (kDefaultFailureStrain if unknown)
//   hardening h = (eps_u - yield_strain) / (failure_strain - eps_u): the plastic branch
//   reaches UTS when the bond breaks
// Deviatoric bond [ours, docs/model.md section 2c]: the ductile bond's yield strain,
// hardening and failure strain (a bar's mean stretch stays small once its lateral
// bonds flow shorter, so it yields where the ductile bond does; measured within 11 %,
// docs/materials.md; its lattice hardens by itself, so a calibrated set replaces the
// hardening, and the failure strain, by its own: calibration/hardening_search.hpp), and
//   cavitation_strain = sigma_spall / (3 K)  (uniaxial strain after yield: sigma_zz = 3 K e
//   of the inclined bonds; sigma_spall: the material's spall strength, measured or Grady's
//   energy limit sqrt(2 rho c0^2 Y eps_c), materials/spall_strength.hpp)
// With [model] parameters = "calibrated", and with "auto" (the default) where the
// material has a set and [model] gives none of stiffness, epsilon, sigma, mie_n and
// mie_m, the calibrated set of the material scales k and sets the exponents first: a
// user material's own set ([material.calibrated], looked up in user_materials), else
// the shipped one (materials/calibrated_sets.hpp); the ductile strains then use the
// lattice's own K = 2 sqrt2 k / (3 r0) in place of K, and a deviatoric bond takes the
// set's deviatoric failure-strain factor and hardening where it has them.
// "auto" without a set, or with one of those pair overrides, is "derived": the set is
// fitted as a whole, and its exponents under a user's k (or sigma, an LJ 12-6 length)
// would be a model nobody calibrated.
// Then every override of the scenario's [model] table replaces its derived value.
ParticleModel derive_particle_model(const MaterialProperties& material, const ModelSpec& model,
                                    std::span<const UserMaterial> user_materials = {});

// Whether [model] sets a pair parameter itself (stiffness, epsilon, sigma, mie_n, mie_m):
// then parameters = "auto" takes no calibrated set.
bool sets_pair_parameters(const ModelSpec& model);

}  // namespace hvisim
