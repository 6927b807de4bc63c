#include "dem/forces.hpp"

#include <cmath>
#include <limits>

namespace hvisim {

std::uint64_t compute_forces(ParticleState& s, BondSlots& bonds, const NeighborList& neighbors,
                             const InteractionTable& table, double half_dt_s, PotentialEnergies* energies) {
  const std::size_t n = s.size();
  const double r0 = table.r0_m;
  const double r0_sq = r0 * r0;
  const double sigma_sq = table.sigma_m * table.sigma_m;
  if (energies) {
    energies->pair_J.resize(n);
    energies->bond_J.resize(n);
    energies->min_pair_distance_m.resize(n);
  }
  std::uint64_t cleared = 0;

#pragma omp parallel for schedule(dynamic, 512) reduction(+ : cleared)
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = s.x_m[i], yi = s.y_m[i], zi = s.z_m[i];
    const int mi = s.material[i];
    double fx = 0, fy = 0, fz = 0, pair_J = 0, bond_J = 0;
    double min_r2 = std::numeric_limits<double>::infinity();

    // Repulsion: every pair closer than r0, bonded or not.
    for (std::uint64_t k = neighbors.offset[i]; k < neighbors.offset[i + 1]; ++k) {
      const std::uint32_t j = neighbors.index[k];
      const double dx = xi - s.x_m[j], dy = yi - s.y_m[j], dz = zi - s.z_m[j];
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= r0_sq) continue;
      const ForceAndEnergy fe = lj_repulsion(r2, table.epsilon(mi, s.material[j]), sigma_sq);
      fx += fe.force_over_r * dx;
      fy += fe.force_over_r * dy;
      fz += fe.force_over_r * dz;
      pair_J += 0.5 * fe.energy_J;
      min_r2 = std::min(min_r2, r2);
    }

    // Cohesion: bonds in tension. Bonds join particles of one body, so of one material.
    const double k_bond = table.stiffness_N_per_m[static_cast<std::size_t>(mi)];
    const double r_fail = table.failure_length_m[static_cast<std::size_t>(mi)];
    std::uint32_t* slot = bonds.of(i);
    double broken_fx = 0, broken_fy = 0, broken_fz = 0, broken_J = 0;
    bool broke = false;
    for (int b = 0; b < kMaxBondsPerParticle; ++b) {
      const std::uint32_t j = slot[b];
      if (j == kNoBond) continue;
      const double dx = xi - s.x_m[j], dy = yi - s.y_m[j], dz = zi - s.z_m[j];
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 < r0_sq) continue;  // compression: the LJ branch above acts
      const double r = std::sqrt(r2);
      const ForceAndEnergy fe = hooke_tension(r, r0, k_bond);
      if (r > r_fail) {
        slot[b] = kNoBond;
        broke = true;
        broken_J += 0.5 * fe.energy_J;
        broken_fx += fe.force_over_r * dx;
        broken_fy += fe.force_over_r * dy;
        broken_fz += fe.force_over_r * dz;
        ++cleared;
        continue;
      }
      fx += fe.force_over_r * dx;
      fy += fe.force_over_r * dy;
      fz += fe.force_over_r * dz;
      bond_J += 0.5 * fe.energy_J;
    }
    if (broke) {
      double kick_J = 0;  // dK_i of the header: what the broken force would have added
      if (!s.fixed[i] && half_dt_s > 0) {
        const double m = table.mass_kg[static_cast<std::size_t>(mi)], c = half_dt_s / m;
        const double ux = s.vx_m_per_s[i] + c * fx, uy = s.vy_m_per_s[i] + c * fy,
                     uz = s.vz_m_per_s[i] + c * fz;
        const double wx = ux + c * broken_fx, wy = uy + c * broken_fy, wz = uz + c * broken_fz;
        kick_J = 0.5 * m * ((wx * wx + wy * wy + wz * wz) - (ux * ux + uy * uy + uz * uz));
      }
      s.broken_energy_J[i] += broken_J + kick_J;
    }

    s.fx_N[i] = fx;
    s.fy_N[i] = fy;
    s.fz_N[i] = fz;
    if (energies) {
      energies->pair_J[i] = pair_J;
      energies->bond_J[i] = bond_J;
      energies->min_pair_distance_m[i] = std::sqrt(min_r2);
    }
  }
  return cleared;
}

}  // namespace hvisim
