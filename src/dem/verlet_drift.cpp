#include "dem/verlet_drift.hpp"

#include <algorithm>

namespace hvisim {

double open_kick_and_drift(ParticleState& s, const std::vector<double>& inverse_mass_per_kg,
                           const std::uint8_t* skip, double dt_s) {
  const std::size_t n = s.size();
  const double half_dt = 0.5 * dt_s;
  double max_v2 = 0;
#pragma omp parallel for schedule(static) reduction(max : max_v2)
  for (std::size_t i = 0; i < n; ++i) {
    if (s.fixed[i] || (skip && skip[i])) continue;
    const double c = half_dt * inverse_mass_per_kg[static_cast<std::size_t>(s.material[i])];
    const double vx = s.vx_m_per_s[i] + c * s.fx_N[i];
    const double vy = s.vy_m_per_s[i] + c * s.fy_N[i];
    const double vz = s.vz_m_per_s[i] + c * s.fz_N[i];
    s.vx_m_per_s[i] = vx;
    s.vy_m_per_s[i] = vy;
    s.vz_m_per_s[i] = vz;
    s.x_m[i] += dt_s * vx;
    s.y_m[i] += dt_s * vy;
    s.z_m[i] += dt_s * vz;
    max_v2 = std::max(max_v2, vx * vx + vy * vy + vz * vz);
  }
  return max_v2;
}

}  // namespace hvisim
