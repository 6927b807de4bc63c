#include "materials/model_parameters.hpp"

#include "materials/calibrated_sets.hpp"
#include "materials/spall_strength.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hvisim {

double lattice_volume_per_particle_m3(LatticeType lattice, double spacing_m) {
  switch (lattice) {
    case LatticeType::fcc:
    case LatticeType::hcp:
      return spacing_m * spacing_m * spacing_m / std::sqrt(2.0);
  }
  return 0.0;
}

double mie_sigma_m(double r0_m, double n, double m) { return r0_m * std::pow(m / n, 1.0 / (n - m)); }

bool sets_pair_parameters(const ModelSpec& model) {
  return model.stiffness_N_per_m || model.epsilon_J || model.sigma_m || model.mie_n || model.mie_m;
}

ParticleModel derive_particle_model(const MaterialProperties& material, const ModelSpec& model,
                                    std::span<const UserMaterial> user_materials) {
  ParticleModel p;
  p.material = material.name;
  p.spacing_m = model.spacing_m;
  const double r0 = p.spacing_m;

  p.mass_kg = material.density_kg_per_m3 * lattice_volume_per_particle_m3(model.lattice, r0);
  p.stiffness_N_per_m = 3.0 * r0 * material.bulk_modulus_Pa() / (2.0 * std::sqrt(2.0));
  const bool wants_set = model.parameters == ParameterSource::calibrated ||
                         (model.parameters == ParameterSource::automatic && !sets_pair_parameters(model));
  const CalibratedSet* set =
      wants_set ? find_calibrated_set(material.name, model.lattice, user_materials) : nullptr;
  if (!set && model.parameters == ParameterSource::calibrated) {
    if (const UserMaterial* user = find_user_material(material.name, user_materials))
      throw std::invalid_argument(fmt::format(
          "no calibrated set for {} on this lattice: {}; use parameters = \"auto\" or \"derived\", or run "
          "hvisim calibrate --material-file FILE -o DIR and name DIR/{}.material.toml with material_file",
          material.name,
          user->calibrated ? "its [material.calibrated] is for the other lattice"
                           : "it has no [material.calibrated] table",
          material.name));
    throw std::invalid_argument(fmt::format(
        "no calibrated set for {} on this lattice (shipped: {}); use parameters = \"auto\" or \"derived\", "
        "or run hvisim calibrate {} and give its [model] values",
        material.name, calibrated_set_names(), material.name));
  }
  if (set) {
    p.from_calibrated_set = true;
    p.stiffness_N_per_m *= set->stiffness_factor;
    p.mie_n = set->mie_n;
    p.mie_m = set->mie_m;
  }
  if (model.mass_kg) p.mass_kg = *model.mass_kg;
  if (model.stiffness_N_per_m) p.stiffness_N_per_m = *model.stiffness_N_per_m;
  if (model.mie_n) p.mie_n = *model.mie_n;
  if (model.mie_m) p.mie_m = *model.mie_m;

  p.bond = model.bond;
  if (p.bond == BondModel::brittle) {
    p.failure_strain = model.failure_strain.value_or(kDefaultFailureStrain);
  } else {
    // The lattice's own bulk modulus, K = 2 sqrt2 k / (3 r0): the material's unless k is
    // overridden or calibrated.
    const double lattice_bulk_modulus_Pa = 2.0 * std::sqrt(2.0) * p.stiffness_N_per_m / (3.0 * r0);
    const double bond_strain_per_stress = 1.0 / (3.0 * lattice_bulk_modulus_Pa);
    p.yield_strain = model.yield_strain.value_or(material.yield_strength_Pa * bond_strain_per_stress);
    const double ultimate_strain = std::max(
        material.ultimate_tensile_strength_Pa.value_or(0.0) * bond_strain_per_stress, p.yield_strain);
    // A calibrated set's deviatoric factors where it has them (calibrated_sets.hpp).
    const bool deviatoric_set = set && p.bond == BondModel::deviatoric && set->deviatoric_hardening;
    const double failure_strain_factor =
        !set             ? 1.0
        : deviatoric_set ? set->deviatoric_failure_strain_factor.value_or(set->failure_strain_factor)
                         : set->failure_strain_factor;
    p.failure_strain = model.failure_strain.value_or(
        material.elongation_at_break.value_or(kDefaultFailureStrain) * failure_strain_factor);
    p.hardening = model.hardening.value_or(
        deviatoric_set ? *set->deviatoric_hardening
        : p.failure_strain > ultimate_strain
            ? std::max(0.0, (ultimate_strain - p.yield_strain) / (p.failure_strain - ultimate_strain))
            : 0.0);
    if (p.bond == BondModel::deviatoric) {
      p.cavitation_strain =
          model.cavitation_strain.value_or(spall_strength_Pa(material) * bond_strain_per_stress);
      p.cavitation_time_s = model.cavitation_time_s.value_or(0.0);
      p.cavitation_exponent = model.cavitation_exponent.value_or(2.0);
    }
  }

  // epsilon follows the (possibly overridden) stiffness unless given itself.
  p.epsilon_J = model.epsilon_J ? *model.epsilon_J : p.stiffness_N_per_m * r0 * r0 / (p.mie_n * p.mie_m);
  p.sigma_m =
      p.mie_n == 12.0 && p.mie_m == 6.0 ? r0 / kLjMinimumOverSigma : mie_sigma_m(r0, p.mie_n, p.mie_m);
  return p;
}

}  // namespace hvisim
