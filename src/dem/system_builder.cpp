#include "dem/system_builder.hpp"

#include "dem/neighbor_list.hpp"
#include "geometry/bodies.hpp"
#include "geometry/lattice.hpp"
#include "materials/materials.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hvisim {

std::uint64_t bond_initial_neighbors(const ParticleState& state, double r0_m, BondSlots& bonds) {
  NeighborList list;
  NeighborListBuilder().build(state, (1.0 + kBondingTolerance) * r0_m, list);
  bonds.resize(state.size());
  std::uint64_t slots = 0;
  for (std::size_t i = 0; i < state.size(); ++i) {
    int used = 0;
    // The list is sorted by storage index, which at build time is id order.
    for (std::uint64_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
      const std::uint32_t j = list.index[k];
      if (state.body[j] != state.body[i]) continue;
      if (used == kMaxBondsPerParticle)
        throw std::logic_error("particle " + std::to_string(state.id[i]) +
                               " has more than 12 initial neighbours");
      bonds.of(i)[used++] = j;
    }
    slots += static_cast<std::uint64_t>(used);
  }
  return slots / 2;
}

BuiltSystem build_system(const Scenario& scenario) {
  BuiltSystem sys;
  const std::vector<BodyPoints> bodies = lay_out_bodies(scenario);

  // Distinct materials, in order of first appearance.
  std::vector<std::string> names;
  for (const BodyPoints& b : bodies)
    if (std::find(names.begin(), names.end(), b.material) == names.end()) names.push_back(b.material);
  for (const std::string& name : names) {
    const MaterialProperties* props = find_material(name);
    if (!props) throw std::invalid_argument("unknown material '" + name + "'");
    sys.materials.push_back(derive_particle_model(*props, scenario.model));
  }

  InteractionTable& t = sys.table;
  t.material_count = static_cast<int>(names.size());
  t.r0_m = scenario.model.spacing_m;
  t.sigma_m = t.r0_m / kLjMinimumOverSigma;
  t.list_cutoff_m = t.r0_m * (1.0 + scenario.model.skin_fraction);
  for (const ParticleModel& a : sys.materials) {
    t.stiffness_N_per_m.push_back(a.stiffness_N_per_m);
    t.failure_length_m.push_back(a.failure_length_m());
    t.mass_kg.push_back(a.mass_kg);
    for (const ParticleModel& b : sys.materials) t.epsilon_J.push_back(std::sqrt(a.epsilon_J * b.epsilon_J));
  }

  std::size_t total = 0;
  for (const BodyPoints& b : bodies) total += b.positions_m.size();
  ParticleState& s = sys.state;
  s.resize(total);
  std::size_t i = 0;
  for (std::size_t body = 0; body < bodies.size(); ++body) {
    const BodyPoints& b = bodies[body];
    const auto mat =
        static_cast<std::int32_t>(std::find(names.begin(), names.end(), b.material) - names.begin());
    BodySummary summary;
    summary.name = b.name;
    summary.material = b.material;
    summary.particles = b.positions_m.size();
    summary.mass_kg = static_cast<double>(summary.particles) * t.mass_kg[static_cast<std::size_t>(mat)];
    summary.nominal_mass_kg = find_material(b.material)->density_kg_per_m3 * b.nominal_volume_m3;
    summary.front_z_m = b.front_z_m;
    summary.rear_z_m = b.rear_z_m;
    for (std::size_t p = 0; p < b.positions_m.size(); ++p, ++i) {
      s.id[i] = i;
      s.x_m[i] = s.x0_m[i] = b.positions_m[p].x;
      s.y_m[i] = s.y0_m[i] = b.positions_m[p].y;
      s.z_m[i] = s.z0_m[i] = b.positions_m[p].z;
      s.vx_m_per_s[i] = b.velocity_m_per_s.x;
      s.vy_m_per_s[i] = b.velocity_m_per_s.y;
      s.vz_m_per_s[i] = b.velocity_m_per_s.z;
      s.body[i] = static_cast<std::int32_t>(body);
      s.material[i] = mat;
      s.fixed[i] = b.fixed[p];
      summary.fixed_particles += b.fixed[p];
    }
    sys.bodies.push_back(summary);
  }

  sys.bond_count = bond_initial_neighbors(s, t.r0_m, sys.bonds);
  for (std::size_t p = 0; p < s.size(); ++p)
    sys.bodies[static_cast<std::size_t>(s.body[p])].bonds +=
        static_cast<std::uint64_t>(sys.bonds.intact_count(p));
  for (BodySummary& b : sys.bodies) b.bonds /= 2;

  // First contact: the leading particle starts kStartGapOverR0 r0 (in z) from the first layer.
  const double vz = scenario.projectile.speed_m_per_s * std::cos(scenario.projectile.obliquity_rad);
  sys.contact_time_s = vz > 0 ? (kStartGapOverR0 - 1.0) * t.r0_m / vz : 0.0;
  return sys;
}

}  // namespace hvisim
