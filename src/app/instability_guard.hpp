// The instability guard: checks made on every measured step that stop a run
// whose numbers have gone wrong, with a message naming the step, the particle,
// the quantity and the likely cause. Thresholds (docs/robustness.md):
//   - any non-finite position or velocity;
//   - two particles closer than kMinPairDistanceOverR0 r0 (the LJ energy there is
//     ~4000 eps, hundreds of times the kinetic energy of a pair at 10 km/s);
//   - |E - E0| / E0 above run.max_energy_drift.
#pragma once

#include "dem/simulation.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hvisim {

inline constexpr double kMinPairDistanceOverR0 = 0.5;

// What the guard looks at: the whole system after a measured step.
struct GuardedState {
  const ParticleState& state;
  std::int64_t step;
  double time_s;
  double r0_m;
  std::size_t closest;  // the particle with the closest neighbour, and that distance
  double closest_distance_m;
};

// Returns a description of the first problem found, or nothing if the state is sound.
std::optional<std::string> find_instability(const GuardedState& s, const EnergyAudit& audit,
                                            double initial_energy_J, double max_energy_drift,
                                            const std::vector<std::string>& body_names);

// The same for a single-process simulation.
std::optional<std::string> find_instability(const Simulation& sim, const EnergyAudit& audit,
                                            double initial_energy_J, double max_energy_drift,
                                            const std::vector<std::string>& body_names);

// Whether the guard would find anything, from the audit alone and a flag for
// non-finite values (which a distributed run reduces over ranks before it gathers
// the state to describe the problem).
bool audit_looks_unstable(const EnergyAudit& audit, bool any_non_finite, std::size_t particles, double r0_m,
                          double initial_energy_J, double max_energy_drift);

}  // namespace hvisim
