// The enumerations of the scenario format, apart from the Scenario struct so that the materials
// library (calibrated sets) can use them without the whole scenario.
#pragma once

namespace hvisim {

enum class ProjectileShape { sphere, cylinder, cuboid };
enum class PlateEdge { free, clamped };
enum class LatticeType { fcc, hcp };
// docs/model.md: the papers' spring; ours with a plastic branch on the bond's own
// stretch; ours with a plastic branch on the bond's deviatoric stretch (stretch less
// the mean stretch of its two particles' bonds) and a cavitation limit.
enum class BondModel { brittle, ductile, deviatoric };
// Bonds that keep a plastic elongation and tally plastic heat.
constexpr bool has_plastic_bonds(BondModel b) { return b != BondModel::brittle; }
// The scenario-file name of a bond model ([model] bond).
constexpr const char* bond_model_name(BondModel b) {
  return b == BondModel::brittle ? "brittle" : b == BondModel::ductile ? "ductile" : "deviatoric";
}

// Where a material's pair parameters (k, the repulsive exponents, the ductile strains)
// come from ([model] parameters; docs/materials.md): its calibrated set where one
// exists and [model] sets no pair parameter itself (the default); always the
// derivation from its properties; always its calibrated set (an error without one).
enum class ParameterSource { automatic, derived, calibrated };
// The scenario-file name of a parameter source ([model] parameters).
constexpr const char* parameter_source_name(ParameterSource p) {
  return p == ParameterSource::automatic ? "auto" : p == ParameterSource::derived ? "derived" : "calibrated";
}

enum class Method { dem };  // "sph" and others come later on the same scenario format.

}  // namespace hvisim
