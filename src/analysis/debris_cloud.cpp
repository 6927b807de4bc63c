// measure_cloud: classifies fragments, then one pass over the particles of the cloud.
#include "analysis/debris_cloud.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hvisim::analysis {
namespace {

void add(OriginPart& part, double m, const std::array<double, 3>& v) {
  part.mass_kg += m;
  for (int a = 0; a < 3; ++a) part.velocity_m_per_s[a] += m * v[a];
  part.kinetic_J += 0.5 * m * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

void finish(OriginPart& part) {
  if (part.mass_kg > 0.0)
    for (double& v : part.velocity_m_per_s) v /= part.mass_kg;
}

}  // namespace

DebrisCloud measure_cloud(const io::Snapshot& s, const Scene& scene, const Fragments& f,
                          const std::vector<double>& mass_kg, std::size_t bumper_main_fragment,
                          double significant_mass_fraction) {
  DebrisCloud c;
  c.in_cloud.assign(f.list.size(), 0);
  if (scene.plates.empty()) return c;
  const double rear_z = scene.plates[0].rear_z_m;
  const auto d = scene.shot_direction();
  const std::array<double, 3> p{rear_z * std::tan(scene.obliquity_rad), 0.0, rear_z};
  double cloud_mass = 0.0;
  for (std::size_t k = 0; k < f.list.size(); ++k) {
    const Fragment& g = f.list[k];
    if (k == bumper_main_fragment || g.main_body > 1 || g.centre_m[2] <= rear_z) continue;
    c.in_cloud[k] = 1;
    ++c.fragments;
    cloud_mass += g.mass_kg;
  }
  if (c.fragments == 0) return c;
  c.present = true;
  std::vector<std::uint8_t> significant(f.list.size(), 0);
  for (std::size_t k = 0; k < f.list.size(); ++k) {
    significant[k] = c.in_cloud[k] && f.list[k].mass_kg >= significant_mass_fraction * cloud_mass;
    c.significant_fragments += significant[k];
  }
  if (c.significant_fragments == 0) {
    significant = c.in_cloud;
    c.significant_fragments = c.fragments;
  }

  double s_min = std::numeric_limits<double>::infinity(), s_max = -s_min;
  std::size_t leading = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const std::uint32_t k = f.label[i];
    if (!c.in_cloud[k]) continue;
    const std::array<double, 3> v{s.vx_m_per_s[i], s.vy_m_per_s[i], s.vz_m_per_s[i]};
    add(c.all, mass_kg[i], v);
    if (s.body[i] == 0) add(c.projectile, mass_kg[i], v);
    if (s.body[i] == 1) add(c.bumper, mass_kg[i], v);
    if (!significant[k]) continue;
    const std::array<double, 3> r{s.x_m[i] - p[0], s.y_m[i] - p[1], s.z_m[i] - p[2]};
    const double along = r[0] * d[0] + r[1] * d[1] + r[2] * d[2];
    const double rho = std::hypot(r[0] - along * d[0], r[1] - along * d[1], r[2] - along * d[2]);
    if (along > s_max) {
      s_max = along;
      leading = k;
    }
    s_min = std::min(s_min, along);
    c.radial_extent_m = std::max(c.radial_extent_m, rho);
  }
  finish(c.all);
  finish(c.projectile);
  finish(c.bumper);
  const Fragment& front = f.list[leading];
  c.leading_edge_position_m = s_max;
  c.leading_edge_velocity_m_per_s =
      front.velocity_m_per_s[0] * d[0] + front.velocity_m_per_s[1] * d[1] + front.velocity_m_per_s[2] * d[2];
  c.length_m = s_max - s_min;
  c.diameter_m = 2.0 * c.radial_extent_m;
  for (std::size_t k = 0; k < f.list.size(); ++k) {
    if (!significant[k]) continue;
    const Fragment& g = f.list[k];
    const std::array<double, 3> r{g.centre_m[0] - p[0], g.centre_m[1] - p[1], g.centre_m[2] - p[2]};
    const double along = r[0] * d[0] + r[1] * d[1] + r[2] * d[2];
    std::array<double, 3> radial{r[0] - along * d[0], r[1] - along * d[1], r[2] - along * d[2]};
    const double vd =
        g.velocity_m_per_s[0] * d[0] + g.velocity_m_per_s[1] * d[1] + g.velocity_m_per_s[2] * d[2];
    const std::array<double, 3> v_perp{g.velocity_m_per_s[0] - vd * d[0], g.velocity_m_per_s[1] - vd * d[1],
                                       g.velocity_m_per_s[2] - vd * d[2]};
    const double rho = std::hypot(radial[0], radial[1], radial[2]);
    const double v_radial =
        rho > 1e-3 * scene.spacing_m
            ? (v_perp[0] * radial[0] + v_perp[1] * radial[1] + v_perp[2] * radial[2]) / rho
            : std::hypot(v_perp[0], v_perp[1], v_perp[2]);
    c.radial_expansion_velocity_m_per_s = std::max(c.radial_expansion_velocity_m_per_s, v_radial);
  }
  return c;
}

}  // namespace hvisim::analysis
