// Lays out the projectile and the plates of a scenario as lattice points.
//
// Frame: the plate normal is +z; the first plate's front face is at z = 0 and
// the plates extend towards +z in flight order. The shot line passes through
// x = y = 0 on the bumper's front face; the projectile flies along
// (sin obliquity, 0, cos obliquity) and starts just in front of the bumper.
#pragma once

#include "geometry/vec3.hpp"
#include "scenario/scenario.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hvisim {

struct BodyPoints {
  std::string name;      // "projectile", "plate1", ...
  std::string material;  // canonical material name
  std::vector<Vec3> positions_m;
  std::vector<std::uint8_t> fixed;  // 1 = held in place (clamped rim)
  Vec3 velocity_m_per_s;
  double nominal_volume_m3 = 0;  // of the requested shape
  double front_z_m = 0;          // plates: z of the front face (the first particle layer lies h/2 behind it)
  double rear_z_m = 0;           // plates: z of the rear face
};

// Returns the projectile first, then the plates in flight order.
// The projectile's leading particle sits `start_gap_over_r0` r0 (along z) in front of
// the bumper's first particle layer, so that contact happens within a few steps.
inline constexpr double kStartGapOverR0 = 1.02;
std::vector<BodyPoints> lay_out_bodies(const Scenario& scenario, double start_gap_over_r0 = kStartGapOverR0);

// Unit vector of the projectile's flight direction.
Vec3 flight_direction(const ProjectileSpec& projectile);

}  // namespace hvisim
