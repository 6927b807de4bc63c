// Automatic time step [ours; docs/model.md section 5]:
//   stiffness:  dt <= dt_safety sqrt(m_min / k_max), where k_max is the stiffest
//               interaction reached: the LJ curvature at the closest approach of a
//               head-on binary collision at the largest relative speed,
//               U_LJ(r_min) = 1/2 mu v_rel^2, or the bond constant if larger;
//   kinematics: dt <= max_step_fraction r0 / v_max (no particle moves more than
//               that fraction of r0 per step).
#pragma once

#include "dem/interactions.hpp"

#include <string>

namespace hvisim {

struct TimeStepChoice {
  double dt_s = 0;
  double stiffness_limit_s = 0;
  double kinematic_limit_s = 0;
  double closest_approach_m = 0;     // r_min of the binary-collision estimate
  double max_stiffness_N_per_m = 0;  // k_max
  std::string limited_by;            // "stiffness" or "kinematics"
};

TimeStepChoice choose_time_step(const InteractionTable& table, double max_relative_speed_m_per_s,
                                double dt_safety, double max_step_fraction);

// Distance of closest approach of two particles (materials a, b) meeting head-on at
// relative speed v: the r < r0 with U_LJ(r) = 1/2 mu v^2.
double closest_approach_m(const InteractionTable& table, int a, int b, double relative_speed_m_per_s);

}  // namespace hvisim
