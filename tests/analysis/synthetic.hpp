// Synthetic snapshots for the analysis tests: particles added one by one, FCC plates with holes
// cut out, and bonds between lattice neighbours.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>

#include "analysis/scene.hpp"
#include "io/snapshot_reader.hpp"

namespace hvisim::analysis::testing {

inline void add_particle(io::Snapshot& s, std::array<double, 3> x, std::array<double, 3> v, int body,
                         int material = 0, std::array<double, 3> x0 = {NAN, NAN, NAN}) {
  if (std::isnan(x0[0])) x0 = x;
  s.id.push_back(s.id.size());
  s.x_m.push_back(x[0]);
  s.y_m.push_back(x[1]);
  s.z_m.push_back(x[2]);
  s.vx_m_per_s.push_back(v[0]);
  s.vy_m_per_s.push_back(v[1]);
  s.vz_m_per_s.push_back(v[2]);
  s.x0_m.push_back(x0[0]);
  s.y0_m.push_back(x0[1]);
  s.z0_m.push_back(x0[2]);
  s.body.push_back(body);
  s.material.push_back(material);
  s.intact_bonds.push_back(0);
}

inline void bond(io::Snapshot& s, std::uint32_t i, std::uint32_t j) {
  s.bonds.push_back(i);
  s.bonds.push_back(j);
  s.intact_bonds[i] += 1;
  s.intact_bonds[j] += 1;
  s.has_bonds = true;
}

// An FCC plate of `layers` (001) layers, front face at front_z, |x|, |y| <= half_width, without
// the sites where cut(x, y) is true; bonded to its nearest neighbours. Returns the rear face z.
inline double add_fcc_plate(io::Snapshot& s, double r0, double front_z, int layers, double half_width,
                            int body, const std::function<bool(double, double)>& cut) {
  const double h = r0 / std::sqrt(2.0);
  const auto first = static_cast<std::uint32_t>(s.size());
  const long n = static_cast<long>(std::floor(half_width / h));
  for (long l = 0; l < layers; ++l)
    for (long j = -n; j <= n; ++j)
      for (long i = -n; i <= n; ++i) {
        if (((i + j + l) % 2 + 2) % 2 != 0) continue;
        const double x = static_cast<double>(i) * h, y = static_cast<double>(j) * h;
        if (cut(x, y)) continue;
        add_particle(s, {x, y, front_z + (static_cast<double>(l) + 0.5) * h}, {0, 0, 0}, body);
      }
  // Bonds: pairs at r0 (brute force over the plate; test plates are small).
  for (std::uint32_t a = first; a < s.size(); ++a)
    for (std::uint32_t b = a + 1; b < s.size(); ++b) {
      const double dx = s.x_m[a] - s.x_m[b], dy = s.y_m[a] - s.y_m[b], dz = s.z_m[a] - s.z_m[b];
      if (std::abs(dx) > 1.1 * r0 || std::abs(dy) > 1.1 * r0 || std::abs(dz) > 1.1 * r0) continue;
      if (dx * dx + dy * dy + dz * dz < 1.05 * 1.05 * r0 * r0) bond(s, a, b);
    }
  s.has_bonds = true;
  return front_z + static_cast<double>(layers) * h;
}

inline Scene scene_with_plates(double r0, const std::vector<std::array<double, 2>>& plate_z,
                               double speed = 5000.0, double diameter = 1e-3) {
  Scene scene;
  scene.spacing_m = r0;
  scene.impact_speed_m_per_s = speed;
  scene.projectile_diameter_m = diameter;
  int body = 1;
  for (const auto& z : plate_z)
    scene.plates.push_back({"plate" + std::to_string(body), body++, z[0], z[1], 0});
  scene.material_mass_kg = {1e-8, 3e-8};
  return scene;
}

}  // namespace hvisim::analysis::testing
