// The pair interactions of the Watson-Steinhauser model as small pure functions,
// usable from any loop (and later from device code). Equations: docs/model.md.
//
//   Repulsion, every pair with r < r0 = 2^(1/6) sigma (paper: LJ 12-6 repulsive branch;
//   the +eps shift that makes U(r0) = 0 is ours):
//     U_LJ(r) = 4 eps [(sigma/r)^12 - (sigma/r)^6] + eps
//     F(r)    = -dU/dr = 24 eps / r [2 (sigma/r)^12 - (sigma/r)^6]      (> 0: pushes apart)
//   Cohesion, bonded pairs with r >= r0 (paper: Hooke spring in tension only):
//     U_b(r)  = 1/2 k (r - r0)^2,   F(r) = -k (r - r0)
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

namespace hvisim {

struct ForceAndEnergy {
  double force_over_r;  // F(r) / r, so that the force on i is force_over_r * (x_i - x_j)
  double energy_J;
};

// LJ repulsive branch for r^2 < r0^2 (the caller checks the cutoff).
inline ForceAndEnergy lj_repulsion(double r2, double epsilon_J, double sigma2_m2) {
  const double s2 = sigma2_m2 / r2;
  const double s6 = s2 * s2 * s2;
  return {24.0 * epsilon_J * s6 * (2.0 * s6 - 1.0) / r2, 4.0 * epsilon_J * s6 * (s6 - 1.0) + epsilon_J};
}

// Curvature d2U/dr2 of the LJ branch at distance r: the stiffness of a pair there.
inline double lj_curvature_N_per_m(double r_m, double epsilon_J, double sigma_m) {
  const double s6 = std::pow(sigma_m / r_m, 6);
  return 4.0 * epsilon_J * (156.0 * s6 * s6 - 42.0 * s6) / (r_m * r_m);
}

// Hooke bond in tension, r >= r0.
inline ForceAndEnergy hooke_tension(double r, double r0, double k) {
  const double stretch = r - r0;
  return {-k * stretch / r, 0.5 * k * stretch * stretch};
}

// Parameters the force loop needs, per material and per material pair.
struct InteractionTable {
  int material_count = 0;
  double r0_m = 0;  // common spacing: LJ minimum and bond rest length
  double sigma_m = 0;
  double list_cutoff_m = 0;               // r0 (1 + skin): neighbour list radius
  std::vector<double> epsilon_J;          // [a * material_count + b], eps_ab = sqrt(eps_a eps_b) [ours]
  std::vector<double> stiffness_N_per_m;  // [a] bond constant of material a
  std::vector<double> failure_length_m;   // [a] r_b = r0 (1 + failure strain)
  std::vector<double> mass_kg;            // [a]

  double epsilon(int a, int b) const { return epsilon_J[static_cast<std::size_t>(a * material_count + b)]; }
};

}  // namespace hvisim
