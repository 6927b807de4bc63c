// measure_projectile: picks the fragment holding most projectile mass and measures it.
#include "analysis/projectile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hvisim::analysis {

ProjectileResult measure_projectile(const io::Snapshot& s, const Scene& scene, const Fragments& f,
                                    double fragmented_below) {
  ProjectileResult p;
  double best = 0.0;
  for (std::size_t k = 0; k < f.list.size(); ++k) {
    const auto& by_body = f.list[k].mass_by_body_kg;
    const double m = by_body.empty() ? 0.0 : by_body[0];
    p.mass_kg += m;
    if (m > best) {
      best = m;
      p.fragment = k;
    }
  }
  if (!(p.mass_kg > 0.0)) return p;
  p.present = true;
  const Fragment& g = f.list[p.fragment];
  p.largest_fragment_mass_fraction = best / p.mass_kg;
  p.residual_velocity_m_per_s = g.velocity_m_per_s;
  p.residual_speed_m_per_s = std::hypot(g.velocity_m_per_s[0], g.velocity_m_per_s[1], g.velocity_m_per_s[2]);
  const auto d = scene.shot_direction();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (f.label[i] != p.fragment || s.body[i] != 0) continue;
    const double along = s.x_m[i] * d[0] + s.y_m[i] * d[1] + s.z_m[i] * d[2];
    lo = std::min(lo, along);
    hi = std::max(hi, along);
  }
  p.height_m = hi - lo + scene.layer_spacing_m();
  p.fragmented = p.largest_fragment_mass_fraction < fragmented_below;
  return p;
}

}  // namespace hvisim::analysis
