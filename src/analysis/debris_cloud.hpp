// The debris cloud: projectile and bumper material that has passed the bumper.
//   cloud fragments: fragments other than the bumper's main fragment whose main body is the
//     projectile (0) or the bumper (1) and whose centre of mass lies behind the bumper's rear face;
//   significant fragments: cloud fragments of at least significant_mass_fraction of the cloud
//     mass (default 10⁻³); the front and the size are taken from these, so that single fast
//     particles do not set them (all cloud fragments if none qualifies);
//   coordinates: s = (x − p)·d along the shot line d, from the point p where it crosses the
//     bumper's rear face; radial distance ρ = |(x − p) − s d|;
//   leading edge: the largest s of a significant fragment's particle; its velocity: that
//     fragment's centre-of-mass velocity along d;
//   radial extent: the largest ρ of a significant fragment's particle; radial expansion
//     velocity: the largest radial component V·e_ρ of a significant fragment's velocity, with e_ρ
//     the radial direction of its centre of mass;
//   length = max s − min s, diameter = 2 · radial extent (significant fragments' particles);
//   centre-of-mass velocity of the cloud, and of its projectile and bumper material separately.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "analysis/fragments.hpp"
#include "analysis/scene.hpp"
#include "io/snapshot_reader.hpp"

namespace hvisim::analysis {

struct OriginPart {
  double mass_kg = 0.0;
  std::array<double, 3> velocity_m_per_s{};  // centre-of-mass velocity
  double kinetic_J = 0.0;
};

struct DebrisCloud {
  bool present = false;
  std::size_t fragments = 0;
  std::size_t significant_fragments = 0;
  OriginPart all, projectile, bumper;
  double leading_edge_position_m = 0.0;
  double leading_edge_velocity_m_per_s = 0.0;
  double radial_extent_m = 0.0;
  double radial_expansion_velocity_m_per_s = 0.0;
  double length_m = 0.0;
  double diameter_m = 0.0;
  std::vector<std::uint8_t> in_cloud;  // per fragment: 1 = part of the cloud
};

DebrisCloud measure_cloud(const io::Snapshot& s, const Scene& scene, const Fragments& f,
                          const std::vector<double>& mass_kg, std::size_t bumper_main_fragment,
                          double significant_mass_fraction);

}  // namespace hvisim::analysis
