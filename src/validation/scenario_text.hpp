// The scenarios of the validation cases as TOML text (the format of examples/*.toml): a sphere
// on one plate or on a bumper and rear wall. Values are written in SI with every digit a double
// needs, each with its unit in a comment, so that loading the text gives exactly these numbers.
#pragma once

#include "scenario/scenario_enums.hpp"

#include <string>
#include <vector>

namespace hvisim::validation {

struct PlateText {
  double thickness_m = 0;
  double width_m = 0;
  double gap_m = 0;  // free space from the previous plate's rear face (0 for the bumper)
  std::string material;
};

struct SphereScenario {
  std::vector<std::string> comment;  // lines at the top, without '#'
  double diameter_m = 0;
  std::string projectile_material;
  double speed_m_per_s = 0;
  double obliquity_rad = 0;
  std::vector<PlateText> plates;  // in flight order
  double spacing_m = 0;
  ParameterSource parameters = ParameterSource::automatic;  // [model] parameters
  BondModel bond = BondModel::brittle;                      // [model] bond
  double end_time_s = 0;
  double snapshot_every_s = 0;
};

std::string scenario_toml(const SphereScenario& s);

// The number of FCC layers the builder gives a plate: round(t / h), h = r0 / sqrt 2, at least 1.
long fcc_layers(double thickness_m, double spacing_m);

}  // namespace hvisim::validation
