// The instability guard: checks made on every measured step that stop a run
// whose numbers have gone wrong, with a message naming the step, the particle,
// the quantity and the likely cause. Thresholds (docs/robustness.md):
//   - any non-finite position or velocity;
//   - two particles closer than kMinPairDistanceOverR0 r0 (the LJ energy there is
//     ~4000 eps, hundreds of times the kinetic energy of a pair at 10 km/s);
//   - |E - E0| / E0 above run.max_energy_drift.
#pragma once

#include "dem/simulation.hpp"

#include <optional>
#include <string>

namespace hvisim {

inline constexpr double kMinPairDistanceOverR0 = 0.5;

// Returns a description of the first problem found, or nothing if the state is sound.
std::optional<std::string> find_instability(const Simulation& sim, const EnergyAudit& audit,
                                            double initial_energy_J, double max_energy_drift,
                                            const std::vector<std::string>& body_names);

}  // namespace hvisim
