// Small scenarios built in code, for engine tests that must not depend on the TOML loader.
#pragma once

#include "scenario/scenario.hpp"

namespace hvisim::testing {

// A sphere of `diameter_m` on one free square plate, normal incidence.
inline Scenario sphere_on_plate(double diameter_m, double thickness_m, double width_m, double speed_m_per_s,
                                double spacing_m, double end_time_s) {
  Scenario s;
  s.projectile.shape = ProjectileShape::sphere;
  s.projectile.diameter_m = diameter_m;
  s.projectile.material = "Al2017-T4";
  s.projectile.speed_m_per_s = speed_m_per_s;
  PlateSpec plate;
  plate.thickness_m = thickness_m;
  plate.width_m = width_m;
  plate.material = "Al6061-T6";
  s.plates.push_back(plate);
  s.model.spacing_m = spacing_m;
  s.run.end_time_s = end_time_s;
  s.run.snapshot_every_s = end_time_s;
  return s;
}

}  // namespace hvisim::testing
