// Limits on the size of a run, checked when a scenario is loaded, so that absurd numbers are a clear error
// rather than an out-of-memory crash or an overflowing step count: the particle estimate stays within the
// engine's 32-bit indices, simulated times within a second, and end_time / dt (for an explicit dt) within
// 10^12 steps. (With the automatic dt, the step count is only known once the system is built.)
#pragma once

#include <toml++/toml.h>

#include "scenario/diagnostics.hpp"
#include "scenario/scenario.hpp"

namespace hvisim {

// Estimated particles (FCC and HCP both hold sqrt(2) / spacing^3 per unit volume) at most this many.
inline constexpr double kMaxParticles = 2147483648.0;  // 2^31
// end_time, snapshot_every and energy_every at most this (an impact lasts microseconds to milliseconds).
inline constexpr double kMaxSimulatedTime_s = 1.0;
// With an explicit dt, end_time / dt at most this many steps.
inline constexpr double kMaxSteps = 1e12;

// Estimated particle count of the bodies, from their nominal volumes; 0 if a size or the spacing is unknown.
double estimated_particles(const Scenario& scenario);

// Reports values outside the limits above. Values left at 0 (missing or invalid, already reported) are
// not compared.
void check_limits(const Scenario& scenario, const toml::table& root, Diagnostics& diagnostics);

}  // namespace hvisim
