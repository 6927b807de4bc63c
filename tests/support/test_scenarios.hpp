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

// A 1.6 mm sphere at 6 km/s through a 0.4 mm bumper onto a rear wall 2 mm behind it.
inline Scenario tiny_whipple() {
  Scenario s = sphere_on_plate(1.6e-3, 0.4e-3, 4e-3, 6000, 0.2e-3, 0.8e-6);
  PlateSpec wall = s.plates[0];
  wall.width_m = 6e-3;
  wall.gap_m = 2e-3;
  s.plates.push_back(wall);
  return s;
}

}  // namespace hvisim::testing
