// The first half of a velocity-Verlet step, shared by the single-process engine and
// each rank of the distributed one: v += dt/2 f/m, then x += dt v.
#pragma once

#include "dem/particle_state.hpp"
#include "geometry/vec3.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace hvisim {

class ThreadRanges;  // thread_ranges.hpp

// What the neighbour-list trigger needs from the velocities after the kick:
//  - max_relative_v2, the largest |v_i - w|^2 for the reference velocity w passed in,
//    in (m/s)^2;
//  - the box [lowest, highest] that holds every velocity, per component, in m/s, whose
//    centre is the next step's reference velocity.
// Fixed particles do not drift: they count with v = 0.
// With nothing kicked (every particle skipped) the box is empty (lowest > highest).
struct DriftSpeeds {
  double max_relative_v2 = 0;
  Vec3 lowest_m_per_s, highest_m_per_s;
  bool empty() const { return !(lowest_m_per_s.x <= highest_m_per_s.x); }
  Vec3 centre_m_per_s() const { return empty() ? Vec3{} : 0.5 * (lowest_m_per_s + highest_m_per_s); }
};

// Kicks and drifts every particle that is neither fixed nor flagged in `skip`
// (may be null: sleeping bodies, ghost copies of another rank's particles).
// inverse_mass_per_kg is indexed by material. The threads take `ranges` when given
// (for these particles, skipping the same ones), otherwise ranges of equal awake particles.
//
// The reference velocity serves the list's skin test. A pair left out of the list was
// farther apart than cutoff + skin at the build; since then each particle moved by
// d_i = sum dt v_i, so for any reference velocities w (one per step, the same for all
// particles) with U = sum dt w:
//   |d_i - d_j| <= |d_i - U| + |d_j - U| <= 2 sum dt max_k |v_k - w|,
// and the pair cannot have come within the cutoff while that bound is below the skin.
// With w at the centre of the velocity box, a projectile flying into a plate at rest
// moves twice as far between builds as with w = 0 (the bound then is |v|/2, not |v|).
DriftSpeeds open_kick_and_drift(ParticleState& state, const std::vector<double>& inverse_mass_per_kg,
                                const std::uint8_t* skip, double dt_s, Vec3 reference_m_per_s,
                                const ThreadRanges* ranges = nullptr);

// The neighbour-list rebuild trigger of both engines: the bound above, sum dt max |v - w|
// since the last build, and the reference velocity w of the next drift (the centre of
// the last velocity box; it carries over builds). A build is due once the bound passes
// skin/2; no reference positions are stored or read.
class RebuildTrigger {
 public:
  Vec3 reference_m_per_s() const { return reference_m_per_s_; }
  void add(const DriftSpeeds& speeds, double dt_s) {
    bound_m_ += dt_s * std::sqrt(speeds.max_relative_v2);
    reference_m_per_s_ = speeds.centre_m_per_s();
  }
  bool due(double skin_m) const { return bound_m_ > 0.5 * skin_m; }
  void built() { bound_m_ = 0; }

 private:
  double bound_m_ = 0;
  Vec3 reference_m_per_s_;
};

}  // namespace hvisim
