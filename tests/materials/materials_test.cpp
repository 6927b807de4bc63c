// Built-in materials and the derivation of the particle model from their properties.
#include "materials/materials.hpp"
#include "materials/calibrated_sets.hpp"
#include "materials/model_parameters.hpp"
#include "materials/spall_strength.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hvisim {
namespace {

TEST(Materials, NamesAreFoundWithAnySpellingOfThePrefix) {
  ASSERT_NE(find_material("Al6061-T6"), nullptr);
  EXPECT_EQ(find_material("al 6061-t6"), find_material("Al6061-T6"));
  EXPECT_EQ(find_material("AA6061-T6"), find_material("Al6061-T6"));
  EXPECT_EQ(find_material("Al6061-T6")->name, "Al6061-T6");
  EXPECT_EQ(find_material("unobtainium"), nullptr);
  EXPECT_EQ(find_material(""), nullptr);
  EXPECT_NE(builtin_material_names().find("Al2017-T4"), std::string::npos);
}

TEST(Materials, EveryBuiltInMaterialHasPlausibleAluminiumProperties) {
  for (const MaterialProperties& m : builtin_materials()) {
    EXPECT_GT(m.density_kg_per_m3, 2600) << m.name;
    EXPECT_LT(m.density_kg_per_m3, 2900) << m.name;
    // Bulk sound speed of aluminium alloys: 4.8-5.5 km/s.
    EXPECT_GT(m.bulk_sound_speed_m_per_s, 4800) << m.name;
    EXPECT_LT(m.bulk_sound_speed_m_per_s, 5500) << m.name;
    EXPECT_FALSE(m.sources.empty()) << m.name;
  }
}

TEST(Materials, SoundSpeedFromModuliFollowsIsotropicElasticity) {
  // Al2017-T4: E = 73.1 GPa, G = 27.2 GPa, rho = 2800 -> K = E G / (3 (3G - E)) = 78.1 GPa.
  const MaterialProperties& m = *find_material("Al2017-T4");
  const double K = 73.1e9 * 27.2e9 / (3 * (3 * 27.2e9 - 73.1e9));
  EXPECT_NEAR(m.bulk_modulus_Pa(), K, 1e-6 * K);
}

TEST(ModelParameters, DerivationMatchesTheLatticeFormulas) {
  const MaterialProperties& al = *find_material("Al6061-T6");
  ModelSpec spec;
  spec.parameters = ParameterSource::derived;  // the derivation itself
  spec.spacing_m = 0.2e-3;
  const ParticleModel p = derive_particle_model(al, spec);
  const double r0 = spec.spacing_m;
  EXPECT_DOUBLE_EQ(p.mass_kg, al.density_kg_per_m3 * r0 * r0 * r0 / std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(p.stiffness_N_per_m, 3 * r0 * al.bulk_modulus_Pa() / (2 * std::sqrt(2.0)));
  EXPECT_DOUBLE_EQ(p.epsilon_J, p.stiffness_N_per_m * r0 * r0 / 72);
  EXPECT_DOUBLE_EQ(p.sigma_m * std::pow(2.0, 1.0 / 6.0), r0);
  EXPECT_DOUBLE_EQ(p.failure_strain, kDefaultFailureStrain);
  // Bulk sound speed of the lattice, c_B = r0 sqrt(2k / 3m), equals the material's c0.
  EXPECT_NEAR(r0 * std::sqrt(2 * p.stiffness_N_per_m / (3 * p.mass_kg)), al.bulk_sound_speed_m_per_s,
              1e-9 * 5240);
  // The worked example of the physics notes: a = 0.2 mm, K ~ 74 GPa -> k ~ 1.6e7 N/m, m ~ 1.5e-8 kg.
  EXPECT_NEAR(p.stiffness_N_per_m, 1.6e7, 0.1e7);
  EXPECT_NEAR(p.mass_kg, 1.53e-8, 0.02e-8);
}

TEST(ModelParameters, OverridesReplaceDerivedValuesAndEpsilonFollowsStiffness) {
  const MaterialProperties& al = *find_material("Al6061-T6");
  ModelSpec spec;
  spec.parameters = ParameterSource::derived;  // the derivation itself
  spec.spacing_m = 1e-4;
  spec.stiffness_N_per_m = 2e7;
  spec.failure_strain = 0.1;
  spec.mass_kg = 3e-9;
  ParticleModel p = derive_particle_model(al, spec);
  EXPECT_EQ(p.stiffness_N_per_m, 2e7);
  EXPECT_EQ(p.failure_strain, 0.1);
  EXPECT_EQ(p.mass_kg, 3e-9);
  EXPECT_DOUBLE_EQ(p.epsilon_J, 2e7 * 1e-8 / 72);
  spec.epsilon_J = 1e-3;
  p = derive_particle_model(al, spec);
  EXPECT_EQ(p.epsilon_J, 1e-3);
  EXPECT_DOUBLE_EQ(p.failure_length_m(), 1.1e-4);
}

TEST(ModelParameters, MieExponentsKeepTheCurvatureAtR0) {
  const MaterialProperties& al = *find_material("Al6061-T6");
  ModelSpec spec;
  spec.parameters = ParameterSource::derived;  // the derivation itself
  spec.spacing_m = 1e-4;
  spec.mie_n = 7;
  spec.mie_m = 3;
  const ParticleModel p = derive_particle_model(al, spec);
  EXPECT_DOUBLE_EQ(p.epsilon_J, p.stiffness_N_per_m * 1e-8 / 21);  // U''(r0) = n m eps / r0^2 = k
  EXPECT_DOUBLE_EQ(p.sigma_m, 1e-4 * std::pow(3.0 / 7.0, 1.0 / 4.0));
  EXPECT_EQ(p.bond, BondModel::brittle);
}

TEST(ModelParameters, DuctileBondIsDerivedFromYieldUltimateStrengthAndElongation) {
  const MaterialProperties& al = *find_material("Al6061-T6");
  ASSERT_TRUE(al.ultimate_tensile_strength_Pa && al.elongation_at_break);
  ModelSpec spec;
  spec.parameters = ParameterSource::derived;  // the derivation itself
  spec.spacing_m = 1e-4;
  spec.bond = BondModel::ductile;
  const ParticleModel p = derive_particle_model(al, spec);
  const double three_k = 3 * al.bulk_modulus_Pa();
  EXPECT_DOUBLE_EQ(p.yield_strain, al.yield_strength_Pa / three_k);
  EXPECT_DOUBLE_EQ(p.failure_strain, *al.elongation_at_break);
  // The plastic branch reaches UTS at the failure strain: eps_y + h p_f = eps_u with
  // p_f = (eps_f - eps_y) / (1 + h).
  const double p_f = (p.failure_strain - p.yield_strain) / (1 + p.hardening);
  EXPECT_NEAR(p.yield_strain + p.hardening * p_f, *al.ultimate_tensile_strength_Pa / three_k, 1e-12);
  EXPECT_GT(p.hardening, 0.0);
  // Overrides win, and the hardening follows an overridden yield strain.
  spec.yield_strain = 0.002;
  spec.failure_strain = 0.2;
  const ParticleModel q = derive_particle_model(al, spec);
  EXPECT_EQ(q.yield_strain, 0.002);
  EXPECT_EQ(q.failure_strain, 0.2);
  const double q_f = (q.failure_strain - q.yield_strain) / (1 + q.hardening);
  EXPECT_NEAR(q.yield_strain + q.hardening * q_f, std::max(0.002, *al.ultimate_tensile_strength_Pa / three_k),
              1e-12);
}

TEST(SpallStrength, IsGradysEnergyLimitFromTheMaterialsOwnPropertiesUnlessMeasured) {
  // sqrt(2 rho c0^2 Y eps_c) with eps_c = 0.15, evaluated by hand from the table's values.
  const MaterialProperties& al6061 = *find_material("Al6061-T6");
  EXPECT_NEAR(grady_spall_strength_Pa(al6061), std::sqrt(2 * 2703.0 * 5240.0 * 5240.0 * 276e6 * 0.15), 1.0);
  EXPECT_NEAR(grady_spall_strength_Pa(al6061), 2.479e9, 1e6);
  EXPECT_NEAR(grady_spall_strength_Pa(*find_material("Al2024-T3")), 2.858e9, 1e6);
  EXPECT_NEAR(grady_spall_strength_Pa(*find_material("Al1100-O")), 0.823e9, 1e6);  // soft: Y = 34 MPa
  EXPECT_EQ(spall_strength_Pa(al6061), grady_spall_strength_Pa(al6061));
  EXPECT_STREQ(spall_strength_origin(al6061), "Grady energy limit");
  // The energy balance: sigma^2 / (2 rho c0^2) = Y eps_c, so four times the yield doubles it.
  MaterialProperties stronger = al6061;
  stronger.yield_strength_Pa *= 4;
  EXPECT_NEAR(grady_spall_strength_Pa(stronger), 2 * grady_spall_strength_Pa(al6061), 1.0);
  // A measured value wins.
  MaterialProperties measured = al6061;
  measured.spall_strength_Pa = 1.3e9;
  EXPECT_EQ(spall_strength_Pa(measured), 1.3e9);
  EXPECT_STREQ(spall_strength_origin(measured), "measured");
  ModelSpec spec;
  spec.parameters = ParameterSource::derived;  // the derivation itself
  spec.spacing_m = 1e-4;
  spec.bond = BondModel::deviatoric;
  EXPECT_DOUBLE_EQ(derive_particle_model(measured, spec).cavitation_strain,
                   1.3e9 / (3 * measured.bulk_modulus_Pa()));
}

TEST(ModelParameters, DeviatoricBondTakesTheDuctileStrainsAndACavitationStrainFromSpall) {
  const MaterialProperties& al = *find_material("Al6061-T6");
  ModelSpec spec;
  spec.parameters = ParameterSource::derived;  // the derivation itself
  spec.spacing_m = 1e-4;
  spec.bond = BondModel::ductile;
  const ParticleModel ductile = derive_particle_model(al, spec);
  spec.bond = BondModel::deviatoric;
  const ParticleModel p = derive_particle_model(al, spec);
  EXPECT_EQ(p.bond, BondModel::deviatoric);
  EXPECT_DOUBLE_EQ(p.yield_strain, ductile.yield_strain);
  EXPECT_DOUBLE_EQ(p.hardening, ductile.hardening);
  EXPECT_DOUBLE_EQ(p.failure_strain, ductile.failure_strain);
  // From the material's spall strength, Grady's 2.479 GPa for 6061-T6: eps_c = sigma / (3 K).
  EXPECT_DOUBLE_EQ(p.cavitation_strain, spall_strength_Pa(al) / (3 * al.bulk_modulus_Pa()));
  EXPECT_NEAR(p.cavitation_strain, 2.479e9 / (3 * 74.22e9), 2e-5);
  EXPECT_EQ(ductile.cavitation_strain, 0.0);
  EXPECT_EQ(p.cavitation_time_s, 0.0);  // breaks at once: the criterion without time
  EXPECT_EQ(p.cavitation_exponent, 2.0);
  // Overrides win.
  spec.yield_strain = 0.002;
  spec.cavitation_strain = 0.01;
  spec.cavitation_time_s = 5e-9;
  spec.cavitation_exponent = 1.5;
  const ParticleModel q = derive_particle_model(al, spec);
  EXPECT_EQ(q.yield_strain, 0.002);
  EXPECT_EQ(q.cavitation_strain, 0.01);
  EXPECT_EQ(q.cavitation_time_s, 5e-9);
  EXPECT_EQ(q.cavitation_exponent, 1.5);
}

TEST(ModelParameters, CalibratedSetScalesKAndSetsTheExponents) {
  const MaterialProperties& al = *find_material("Al6061-T6");
  const CalibratedSet* set = find_calibrated_set("Al6061-T6", LatticeType::fcc);
  ASSERT_NE(set, nullptr);
  ModelSpec spec;
  spec.parameters = ParameterSource::derived;  // the derivation itself
  spec.spacing_m = 1e-4;
  const ParticleModel derived = derive_particle_model(al, spec);
  spec.parameters = ParameterSource::calibrated;
  spec.bond = BondModel::ductile;
  const ParticleModel p = derive_particle_model(al, spec);
  EXPECT_DOUBLE_EQ(p.stiffness_N_per_m, set->stiffness_factor * derived.stiffness_N_per_m);
  EXPECT_EQ(p.mie_n, set->mie_n);
  EXPECT_EQ(p.mie_m, set->mie_m);
  EXPECT_DOUBLE_EQ(p.epsilon_J, p.stiffness_N_per_m * 1e-8 / (p.mie_n * p.mie_m));
  // The ductile strains follow the calibrated lattice's K = 2 sqrt2 k / (3 r0).
  const double lattice_k = 2 * std::sqrt(2.0) * p.stiffness_N_per_m / (3 * 1e-4);
  EXPECT_DOUBLE_EQ(p.yield_strain, al.yield_strength_Pa / (3 * lattice_k));
  // An explicit override still wins.
  spec.stiffness_N_per_m = 1e7;
  EXPECT_EQ(derive_particle_model(al, spec).stiffness_N_per_m, 1e7);
}

// The shipped deviatoric factors: the bond's own failure strain and its hardening, which
// for Al 6061-T6 softens (calibration/hardening_search.hpp) within the bond's bound.
TEST(ModelParameters, CalibratedDeviatoricBondTakesTheSetsOwnFailureStrainAndHardening) {
  const MaterialProperties& al = *find_material("Al6061-T6");
  const CalibratedSet* set = find_calibrated_set("Al6061-T6", LatticeType::fcc);
  ASSERT_NE(set, nullptr);
  ASSERT_TRUE(set->deviatoric_hardening && set->deviatoric_failure_strain_factor);
  ModelSpec spec;
  spec.spacing_m = 1e-4;
  spec.parameters = ParameterSource::calibrated;
  spec.bond = BondModel::deviatoric;
  const ParticleModel p = derive_particle_model(al, spec);
  EXPECT_EQ(p.hardening, *set->deviatoric_hardening);
  EXPECT_LT(p.hardening, 0.0);
  EXPECT_GT(p.hardening, -p.yield_strain / (2 * p.failure_strain));  // the bond's softest (docs/model.md 2c)
  EXPECT_DOUBLE_EQ(p.failure_strain, *set->deviatoric_failure_strain_factor * *al.elongation_at_break);
}

// The default, parameters = "auto": the shipped set where the material has one, the
// derivation where it has none, and the derivation when [model] sets a pair parameter.
TEST(ModelParameters, AutoTakesTheShippedSetWhereOneExistsAndTheDerivationElsewhere) {
  ModelSpec spec;
  ASSERT_EQ(spec.parameters, ParameterSource::automatic);  // the default
  spec.spacing_m = 1e-4;
  const MaterialProperties& al6061 = *find_material("Al6061-T6");
  const CalibratedSet* set = find_calibrated_set("Al6061-T6", LatticeType::fcc);
  ASSERT_NE(set, nullptr);
  ModelSpec derived_spec = spec;
  derived_spec.parameters = ParameterSource::derived;
  const ParticleModel derived = derive_particle_model(al6061, derived_spec);
  EXPECT_FALSE(derived.from_calibrated_set);
  EXPECT_EQ(derived.mie_n, 12.0);

  const ParticleModel automatic = derive_particle_model(al6061, spec);
  EXPECT_TRUE(automatic.from_calibrated_set);
  EXPECT_DOUBLE_EQ(automatic.stiffness_N_per_m, set->stiffness_factor * derived.stiffness_N_per_m);
  EXPECT_EQ(automatic.mie_n, set->mie_n);
  EXPECT_EQ(automatic.mie_m, set->mie_m);
  ModelSpec calibrated_spec = spec;
  calibrated_spec.parameters = ParameterSource::calibrated;
  const ParticleModel calibrated = derive_particle_model(al6061, calibrated_spec);
  EXPECT_EQ(automatic.stiffness_N_per_m, calibrated.stiffness_N_per_m);
  EXPECT_EQ(automatic.epsilon_J, calibrated.epsilon_J);

  // Every built-in material has an fcc set, so the default scene is calibrated throughout.
  for (const MaterialProperties& m : builtin_materials()) {
    EXPECT_NE(find_calibrated_set(m.name, LatticeType::fcc), nullptr) << m.name;
    EXPECT_TRUE(derive_particle_model(m, spec).from_calibrated_set) << m.name;
  }
  // None on hcp: the derivation, without an error.
  ModelSpec hcp = spec;
  hcp.lattice = LatticeType::hcp;
  ASSERT_EQ(find_calibrated_set("Al6061-T6", LatticeType::hcp), nullptr);
  ModelSpec hcp_derived = derived_spec;
  hcp_derived.lattice = LatticeType::hcp;
  const ParticleModel on_hcp = derive_particle_model(al6061, hcp);
  EXPECT_FALSE(on_hcp.from_calibrated_set);
  EXPECT_EQ(on_hcp.stiffness_N_per_m, derive_particle_model(al6061, hcp_derived).stiffness_N_per_m);
  EXPECT_EQ(on_hcp.mie_n, 12.0);

  // A pair parameter in [model] turns the set off: its exponents under a user's k (or sigma,
  // the LJ length) would be a model nobody calibrated.
  const auto with = [&](auto set_override) {
    ModelSpec s = spec;
    set_override(s);
    return derive_particle_model(al6061, s);
  };
  const ParticleModel user_k = with([](ModelSpec& s) { s.stiffness_N_per_m = 1e7; });
  EXPECT_FALSE(user_k.from_calibrated_set);
  EXPECT_EQ(user_k.mie_n, 12.0);
  EXPECT_EQ(user_k.stiffness_N_per_m, 1e7);
  EXPECT_FALSE(with([](ModelSpec& s) { s.epsilon_J = 1e-12; }).from_calibrated_set);
  EXPECT_FALSE(with([](ModelSpec& s) { s.sigma_m = 1e-4 / std::pow(2.0, 1.0 / 6.0); }).from_calibrated_set);
  EXPECT_EQ(with([](ModelSpec& s) { s.mie_n = 9; }).mie_m, 6.0);
  EXPECT_EQ(with([](ModelSpec& s) { s.mie_m = 4; }).mie_n, 12.0);
  // Other keys keep it: the failure strain, the bond model, the mass.
  EXPECT_TRUE(with([](ModelSpec& s) { s.failure_strain = 0.1; }).from_calibrated_set);
  EXPECT_TRUE(with([](ModelSpec& s) { s.bond = BondModel::deviatoric; }).from_calibrated_set);
  EXPECT_TRUE(with([](ModelSpec& s) { s.mass_kg = 1e-9; }).from_calibrated_set);
}

TEST(ModelParameters, CalibratedWithoutAShippedSetIsAClearError) {
  ModelSpec spec;
  spec.spacing_m = 1e-4;
  spec.parameters = ParameterSource::calibrated;
  spec.lattice = LatticeType::hcp;  // the shipped sets are for fcc
  try {
    derive_particle_model(*find_material("Al1100-O"), spec);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("no calibrated set for Al1100-O"), std::string::npos) << message;
    EXPECT_NE(message.find("Al6061-T6 (fcc)"), std::string::npos) << message;  // the shipped sets
    EXPECT_NE(message.find("hvisim calibrate"), std::string::npos) << message;
  }
  spec.lattice = LatticeType::fcc;
  EXPECT_TRUE(derive_particle_model(*find_material("Al1100-O"), spec).from_calibrated_set);
}

}  // namespace
}  // namespace hvisim
