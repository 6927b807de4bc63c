// Particle data as structure of arrays: one array per property, indexed by the
// particle's storage slot. `id` is the stable global identity (order of creation);
// storage order may change later (spatial sorting, domain migration), ids never do.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hvisim {

struct ParticleState {
  std::vector<std::uint64_t> id;
  std::vector<double> x_m, y_m, z_m;  // position
  std::vector<double> vx_m_per_s, vy_m_per_s, vz_m_per_s;
  std::vector<double> fx_N, fy_N, fz_N;  // force at the current position
  std::vector<double> x0_m, y0_m, z0_m;  // position at t = 0
  std::vector<std::int32_t> body;        // 0 = projectile, 1.. = plates
  std::vector<std::int32_t> material;    // index into the interaction table
  std::vector<std::uint8_t> fixed;       // 1 = held in place (never moves)
  std::vector<double> broken_energy_J;   // energy removed with this particle's broken bonds (half each side)

  std::size_t size() const { return id.size(); }

  void resize(std::size_t n) {
    for (auto* v : {&x_m, &y_m, &z_m, &vx_m_per_s, &vy_m_per_s, &vz_m_per_s, &fx_N, &fy_N, &fz_N, &x0_m,
                    &y0_m, &z0_m, &broken_energy_J})
      v->assign(n, 0.0);
    id.resize(n);
    body.assign(n, 0);
    material.assign(n, 0);
    fixed.assign(n, 0);
  }
};

}  // namespace hvisim
