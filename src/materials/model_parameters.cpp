#include "materials/model_parameters.hpp"

#include <cmath>

namespace hvisim {

double lattice_volume_per_particle_m3(LatticeType lattice, double spacing_m) {
  switch (lattice) {
    case LatticeType::fcc:
    case LatticeType::hcp:
      return spacing_m * spacing_m * spacing_m / std::sqrt(2.0);
  }
  return 0.0;
}

ParticleModel derive_particle_model(const MaterialProperties& material, const ModelSpec& model) {
  ParticleModel p;
  p.material = material.name;
  p.spacing_m = model.spacing_m;
  const double r0 = p.spacing_m;

  p.mass_kg = material.density_kg_per_m3 * lattice_volume_per_particle_m3(model.lattice, r0);
  const double bulk_modulus_Pa = material.bulk_modulus_Pa();
  p.stiffness_N_per_m = 3.0 * r0 * bulk_modulus_Pa / (2.0 * std::sqrt(2.0));
  p.failure_strain = kDefaultFailureStrain;

  if (model.mass_kg) p.mass_kg = *model.mass_kg;
  if (model.stiffness_N_per_m) p.stiffness_N_per_m = *model.stiffness_N_per_m;
  if (model.failure_strain) p.failure_strain = *model.failure_strain;

  // epsilon follows the (possibly overridden) stiffness unless given itself.
  p.epsilon_J = model.epsilon_J ? *model.epsilon_J : p.stiffness_N_per_m * r0 * r0 / 72.0;
  p.sigma_m = r0 / kLjMinimumOverSigma;
  return p;
}

}  // namespace hvisim
