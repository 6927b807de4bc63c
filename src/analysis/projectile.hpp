// The projectile after impact: its largest remaining piece.
//   largest fragment: the fragment with the most projectile-origin mass (body 0);
//   mass fraction f = (its projectile mass) / (projectile mass);
//   residual velocity: the fragment's centre-of-mass velocity (vector and magnitude);
//   height: the fragment's projectile particles' extent along the shot line d,
//     max(x·d) − min(x·d) + h (h the layer spacing: a body of n layers is n·h thick);
//   fragmented: f < fragmented_below (default 0.5: no piece keeps half the projectile).
#pragma once

#include <array>
#include <cstddef>

#include "analysis/fragments.hpp"
#include "analysis/scene.hpp"
#include "io/snapshot_reader.hpp"

namespace hvisim::analysis {

struct ProjectileResult {
  bool present = false;  // the snapshot has projectile particles
  std::size_t fragment = 0;
  double mass_kg = 0.0;  // projectile mass (all body-0 particles)
  double largest_fragment_mass_fraction = 0.0;
  std::array<double, 3> residual_velocity_m_per_s{};
  double residual_speed_m_per_s = 0.0;
  double height_m = 0.0;
  bool fragmented = false;
};

ProjectileResult measure_projectile(const io::Snapshot& s, const Scene& scene, const Fragments& f,
                                    double fragmented_below);

}  // namespace hvisim::analysis
