#include "dem/simulation.hpp"

#include "dem/deterministic_sum.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cstring>
#include <numeric>

namespace hvisim {

Simulation::Simulation(ParticleState state, BondSlots bonds, InteractionTable table, double dt_s,
                       double skin_fraction)
    : state_(std::move(state)),
      bonds_(std::move(bonds)),
      table_(std::move(table)),
      dt_s_(dt_s),
      skin_m_(skin_fraction * table_.r0_m) {
  table_.list_cutoff_m = table_.r0_m + skin_m_;
  for (double m : table_.mass_kg) inverse_mass_.push_back(1.0 / m);
  builder_.build(state_, table_.list_cutoff_m, neighbors_);
  broken_slots_ += compute_forces(state_, bonds_, neighbors_, table_, 0.0, &energies_);
}

Simulation::Simulation(ParticleState state, BondSlots bonds, InteractionTable table, double dt_s,
                       double skin_fraction, std::int64_t steps_done, std::uint64_t broken_slots)
    : Simulation(std::move(state), std::move(bonds), std::move(table), dt_s, skin_fraction) {
  steps_ = steps_done;
  broken_slots_ += broken_slots;
  time_s_ = measured_time_s_ = static_cast<double>(steps_) * dt_s_;
}

std::pair<std::size_t, double> Simulation::closest_pair() const {
  const auto& d = energies_.min_pair_distance_m;
  const auto it = std::min_element(d.begin(), d.end());
  return it == d.end() ? std::pair<std::size_t, double>{0, 0.0}
                       : std::pair<std::size_t, double>{static_cast<std::size_t>(it - d.begin()), *it};
}

namespace {

// v += (dt/2) f/m for particle i, with c = (dt/2)/m.
inline void kick(ParticleState& s, std::size_t i, double c) {
  s.vx_m_per_s[i] += c * s.fx_N[i];
  s.vy_m_per_s[i] += c * s.fy_N[i];
  s.vz_m_per_s[i] += c * s.fz_N[i];
}

}  // namespace

void Simulation::half_kick() {
  const std::size_t n = state_.size();
  const double half_dt = 0.5 * dt_s_;
  ParticleState& s = state_;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (s.fixed[i]) continue;
    kick(s, i, half_dt * inverse_mass_[static_cast<std::size_t>(s.material[i])]);
  }
}

void Simulation::refresh_neighbors_if_needed() {
  if (builder_.needs_rebuild(state_, skin_m_)) builder_.build(state_, table_.list_cutoff_m, neighbors_);
}

void Simulation::step(bool measure) {
  const std::size_t n = state_.size();
  const double half_dt = 0.5 * dt_s_;
  const double dt = dt_s_;
  ParticleState& s = state_;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (s.fixed[i]) continue;
    kick(s, i, half_dt * inverse_mass_[static_cast<std::size_t>(s.material[i])]);
    s.x_m[i] += dt * s.vx_m_per_s[i];
    s.y_m[i] += dt * s.vy_m_per_s[i];
    s.z_m[i] += dt * s.vz_m_per_s[i];
  }
  refresh_neighbors_if_needed();
  broken_slots_ +=
      compute_forces(state_, bonds_, neighbors_, table_, half_dt, measure ? &energies_ : nullptr);
  half_kick();
  ++steps_;
  time_s_ = static_cast<double>(steps_) * dt_s_;
  if (measure) measured_time_s_ = time_s_;
}

EnergyAudit Simulation::audit() const {
  const ParticleState& s = state_;
  const std::size_t n = s.size();
  auto mass = [&](std::size_t i) { return table_.mass_kg[static_cast<std::size_t>(s.material[i])]; };
  EnergyAudit a;
  a.time_s = measured_time_s_;
  a.kinetic_J = deterministic_sum(n, [&](std::size_t i) {
    const double v2 = s.vx_m_per_s[i] * s.vx_m_per_s[i] + s.vy_m_per_s[i] * s.vy_m_per_s[i] +
                      s.vz_m_per_s[i] * s.vz_m_per_s[i];
    return 0.5 * mass(i) * v2;
  });
  a.pair_J = deterministic_sum(n, [&](std::size_t i) { return energies_.pair_J[i]; });
  a.bond_J = deterministic_sum(n, [&](std::size_t i) { return energies_.bond_J[i]; });
  a.broken_J = deterministic_sum(n, [&](std::size_t i) { return s.broken_energy_J[i]; });
  a.total_J = a.kinetic_J + a.pair_J + a.bond_J + a.broken_J;
  a.px_kg_m_per_s = deterministic_sum(n, [&](std::size_t i) { return mass(i) * s.vx_m_per_s[i]; });
  a.py_kg_m_per_s = deterministic_sum(n, [&](std::size_t i) { return mass(i) * s.vy_m_per_s[i]; });
  a.pz_kg_m_per_s = deterministic_sum(n, [&](std::size_t i) { return mass(i) * s.vz_m_per_s[i]; });
  std::int64_t slots = 0;
  for (std::size_t i = 0; i < n; ++i) slots += bonds_.intact_count(i);
  a.bonds_intact = slots / 2;
  a.min_pair_distance_m =
      energies_.min_pair_distance_m.empty()
          ? 0.0
          : *std::min_element(energies_.min_pair_distance_m.begin(), energies_.min_pair_distance_m.end());
  return a;
}

std::string state_checksum(const ParticleState& s) {
  std::vector<std::size_t> order(s.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.id[a] < s.id[b]; });
  std::uint64_t h = 0xcbf29ce484222325ull;
  auto mix = [&h](double v) {
    unsigned char bytes[sizeof(double)];
    std::memcpy(bytes, &v, sizeof v);
    for (unsigned char c : bytes) {
      h ^= c;
      h *= 0x100000001b3ull;
    }
  };
  for (std::size_t i : order) {
    mix(s.x_m[i]);
    mix(s.y_m[i]);
    mix(s.z_m[i]);
    mix(s.vx_m_per_s[i]);
    mix(s.vy_m_per_s[i]);
    mix(s.vz_m_per_s[i]);
  }
  return fmt::format("{:016x}", h);
}

}  // namespace hvisim
