// The calibrated parameter sets that ship with hvisim (docs/materials.md,
// "Calibrated sets"): the output of `hvisim calibrate`, stored in the form that
// holds at any spacing, a factor on the derived stiffness and the repulsive
// exponents. A scenario takes them by default ([model] parameters = "auto"), or
// requires them with parameters = "calibrated" (materials/model_parameters.hpp).
#pragma once

#include "scenario/scenario_enums.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace hvisim {

struct CalibratedSet {
  std::string material;  // canonical material name
  LatticeType lattice = LatticeType::fcc;
  double stiffness_factor = 1;   // k = factor * 3 r0 rho c0^2 / (2 sqrt 2)
  double mie_n = 12, mie_m = 6;  // repulsive exponents
  // Ductile bond: its failure strain as a factor on the elongation at break, so that the
  // virtual tension bar breaks at the material's elongation (the bar necks and hardens:
  // its strain at break is not the bond's).
  double failure_strain_factor = 1;
  // Deviatoric bond, from `hvisim calibrate --bond deviatoric`: its own failure-strain
  // factor and its hardening, set for the bar's UTS (negative: the bond softens to
  // offset the lattice's own hardening; calibration/hardening_search.hpp). Without
  // them a deviatoric bond takes the ductile factor and the derived hardening.
  std::optional<double> deviatoric_failure_strain_factor, deviatoric_hardening;
  std::string provenance;  // the command that produced it, and what it measured

  friend bool operator==(const CalibratedSet&, const CalibratedSet&) = default;
};

// The shipped set of a material on a lattice, or nullptr.
const CalibratedSet* find_calibrated_set(std::string_view material, LatticeType lattice);

// "Al6061-T6 (fcc), ...": for error messages.
std::string calibrated_set_names();

}  // namespace hvisim
