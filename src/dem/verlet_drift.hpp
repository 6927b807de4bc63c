// The first half of a velocity-Verlet step, shared by the single-process engine and
// each rank of the distributed one: v += dt/2 f/m, then x += dt v.
#pragma once

#include "dem/particle_state.hpp"

#include <cstdint>
#include <vector>

namespace hvisim {

// Kicks and drifts every particle that is neither fixed nor flagged in `skip`
// (may be null: sleeping bodies, ghost copies of another rank's particles).
// inverse_mass_per_kg is indexed by material. Returns the largest |v|^2 after the
// kick, in (m/s)^2, which bounds how far any particle moved (dt |v|).
double open_kick_and_drift(ParticleState& state, const std::vector<double>& inverse_mass_per_kg,
                           const std::uint8_t* skip, double dt_s);

}  // namespace hvisim
