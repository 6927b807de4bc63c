// The particle models a validation case compares: the default (parameters = "auto": each
// material's calibrated set where one ships; brittle bonds) always, and in the full set the
// derived model with the same bond, and the calibrated sets with the ductile and the
// deviatoric bonds (docs/materials.md).
#pragma once

#include "scenario/scenario_enums.hpp"

#include <string>
#include <vector>

namespace hvisim::validation {

struct ModelChoice {
  std::string key;  // folder suffix: default, derived, calibrated_ductile, calibrated_deviatoric
  std::string label;
  ParameterSource parameters = ParameterSource::automatic;  // [model] parameters
  BondModel bond = BondModel::brittle;
};

inline std::vector<ModelChoice> compared_models(bool quick) {
  std::vector<ModelChoice> models{{"default", "default model (calibrated set, brittle bonds)",
                                   ParameterSource::automatic, BondModel::brittle}};
  if (!quick) {
    models.push_back({"derived", "derived model (LJ 12-6, k from the static bulk modulus; brittle bonds)",
                      ParameterSource::derived, BondModel::brittle});
    models.push_back({"calibrated_ductile", "calibrated set, ductile bonds", ParameterSource::calibrated,
                      BondModel::ductile});
    models.push_back({"calibrated_deviatoric", "calibrated set, deviatoric bonds",
                      ParameterSource::calibrated, BondModel::deviatoric});
  }
  return models;
}

}  // namespace hvisim::validation
