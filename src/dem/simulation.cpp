#include "dem/simulation.hpp"
#include "dem/state_hash.hpp"

#include "dem/deterministic_sum.hpp"
#include "dem/verlet_drift.hpp"
#include "geometry/axis_box.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace hvisim {

Simulation::Simulation(ParticleState state, BondSlots bonds, InteractionTable table, double dt_s,
                       double skin_fraction)
    : state_(std::move(state)),
      bonds_(std::move(bonds)),
      table_(std::move(table)),
      dt_s_(dt_s),
      skin_m_(skin_fraction * table_.r0_m) {
  table_.list_cutoff_m = table_.r0_m + skin_m_;
  if (table_.any_ductile() && !bonds_.plastic()) bonds_.enable_plasticity();
  if (table_.any_cavitation_damage() && !bonds_.has_cavitation_damage()) bonds_.enable_cavitation_damage();
  for (double m : table_.mass_kg) inverse_mass_.push_back(1.0 / m);
  rebuild_neighbors();
  run_force_pass(0.0, true);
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
  if (it == d.end()) return {0, 0.0};
  return {energies_.closest_particle[static_cast<std::size_t>(it - d.begin())], *it};
}

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

}  // namespace

void Simulation::rebuild_neighbors() {
  const Clock::time_point t = Clock::now();
  const std::uint8_t* asleep = asleep_.empty() ? nullptr : asleep_.data();
  // New thread ranges from the force passes since the last build (thread_ranges.hpp).
  balance_.rebalance(state_.size(), asleep);
  // The force arrays serve as the build's scratch: the drift has read them, and the
  // force pass that follows every build overwrites them.
  builder_.build(state_, table_.list_cutoff_m, neighbors_, &bonds_, asleep, nullptr,
                 {state_.fx_N.data(), state_.fy_N.data(), state_.fz_N.data()});
  rebuild_trigger_.built();
  phase_times_.neighbor_build_s += seconds_since(t);
}

void Simulation::run_force_pass(double half_dt_s, bool measure) {
  const Clock::time_point t = Clock::now();
  const ForcePassStats stats = compute_forces(
      state_, bonds_, neighbors_, table_, half_dt_s, measure ? &energies_ : nullptr,
      asleep_.empty() ? nullptr : asleep_.data(), SlotPath::fastest, MeanStretch::computed, &balance_);
  const double wall_s = seconds_since(t);
  broken_slots_ += stats.cleared_slots;
  // Share the pass's wall time out in proportion to the threads' time in each part.
  const double thread_s = stats.slot_thread_s + stats.contact_thread_s + stats.finish_thread_s;
  if (thread_s <= 0) return;
  phase_times_.bond_forces_s += wall_s * stats.slot_thread_s / thread_s;
  phase_times_.contact_forces_s += wall_s * stats.contact_thread_s / thread_s;
  phase_times_.integration_s += wall_s * stats.finish_thread_s / thread_s;
}

void Simulation::step(bool measure) {
  const Clock::time_point t = Clock::now();
  // Opening half kick and drift; its speeds advance the bound on how far any two
  // particles moved towards each other since the last build (verlet_drift.hpp).
  rebuild_trigger_.add(open_kick_and_drift(state_, inverse_mass_, asleep_.empty() ? nullptr : asleep_.data(),
                                           dt_s_, rebuild_trigger_.reference_m_per_s(), &balance_.ranges()),
                       dt_s_);
  const bool woke = !sleeping_bodies_.empty() && wake_reached_bodies();
  const bool moved = rebuild_trigger_.due(skin_m_) || woke;
  phase_times_.integration_s += seconds_since(t);
  if (moved) rebuild_neighbors();
  run_force_pass(0.5 * dt_s_, measure);  // forces, bond failure, closing half kick
  ++steps_;
  time_s_ = static_cast<double>(steps_) * dt_s_;
  if (measure) measured_time_s_ = time_s_;
}

std::vector<int> Simulation::let_untouched_bodies_sleep() {
  const ParticleState& s = state_;
  const std::size_t n = s.size();
  if (n == 0 || !sleeping_bodies_.empty()) return sleeping_bodies_;
  const int bodies = *std::max_element(s.body.begin(), s.body.end()) + 1;
  std::vector<std::uint8_t> at_rest(static_cast<std::size_t>(bodies), 1);
  std::vector<Box> box(static_cast<std::size_t>(bodies),
                       Box{{kInfinity, kInfinity, kInfinity}, {-kInfinity, -kInfinity, -kInfinity}});
  for (std::size_t i = 0; i < n; ++i) {
    const auto b = static_cast<std::size_t>(s.body[i]);
    const bool still = s.vx_m_per_s[i] == 0 && s.vy_m_per_s[i] == 0 && s.vz_m_per_s[i] == 0 &&
                       s.x_m[i] == s.x0_m[i] && s.y_m[i] == s.y0_m[i] && s.z_m[i] == s.z0_m[i];
    if (!still) at_rest[b] = 0;
    const double p[3] = {s.x_m[i], s.y_m[i], s.z_m[i]};
    for (int a = 0; a < 3; ++a) {
      box[b].lo[a] = std::min(box[b].lo[a], p[a]);
      box[b].hi[a] = std::max(box[b].hi[a], p[a]);
    }
  }
  // A body at rest sleeps unless a particle of another body is within the wake distance
  // (bodies touching at the start, e.g. a plate stack without gaps, stay awake).
  const double reach2 = wake_distance_m() * wake_distance_m();
  std::vector<std::uint8_t> near(static_cast<std::size_t>(bodies), 0);
  for (std::size_t i = 0; i < n; ++i)
    for (int b = 0; b < bodies; ++b)
      if (b != s.body[i] && at_rest[static_cast<std::size_t>(b)] &&
          box_distance_squared(box[static_cast<std::size_t>(b)].lo, box[static_cast<std::size_t>(b)].hi,
                               s.x_m[i], s.y_m[i], s.z_m[i]) < reach2)
        near[static_cast<std::size_t>(b)] = 1;
  for (int b = 0; b < bodies; ++b) {
    if (!at_rest[static_cast<std::size_t>(b)] || near[static_cast<std::size_t>(b)]) continue;
    sleeping_bodies_.push_back(b);
    sleeping_boxes_.push_back(box[static_cast<std::size_t>(b)]);
  }
  if (sleeping_bodies_.empty()) return sleeping_bodies_;
  asleep_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    asleep_[i] =
        std::find(sleeping_bodies_.begin(), sleeping_bodies_.end(), s.body[i]) != sleeping_bodies_.end();
  // Forces and energies as the stepping will see them: zero on the sleepers.
  rebuild_neighbors();
  run_force_pass(0.0, true);
  return sleeping_bodies_;
}

bool Simulation::wake_reached_bodies() {
  const ParticleState& s = state_;
  const std::size_t n = s.size();
  const std::size_t count = sleeping_bodies_.size();
  const double reach2 = wake_distance_m() * wake_distance_m();
  // Closest awake particle to each sleeping box (a max-reduction of "reached" flags).
  std::vector<std::uint8_t> reached(count, 0);
  const std::uint8_t* asleep = asleep_.data();
  const Box* boxes = sleeping_boxes_.data();
  std::uint8_t* hit = reached.data();
#pragma omp parallel for schedule(static) reduction(max : hit[:count])
  for (std::size_t i = 0; i < n; ++i) {
    if (asleep[i]) continue;
    for (std::size_t k = 0; k < count; ++k)
      if (box_distance_squared(boxes[k].lo, boxes[k].hi, s.x_m[i], s.y_m[i], s.z_m[i]) < reach2) hit[k] = 1;
  }
  bool woke = false;
  for (std::size_t k = count; k-- > 0;) {
    if (!reached[k]) continue;
    const int body = sleeping_bodies_[k];
    for (std::size_t i = 0; i < n; ++i)
      if (s.body[i] == body) asleep_[i] = 0;
    sleeping_bodies_.erase(sleeping_bodies_.begin() + static_cast<std::ptrdiff_t>(k));
    sleeping_boxes_.erase(sleeping_boxes_.begin() + static_cast<std::ptrdiff_t>(k));
    woke = true;
  }
  if (woke) {  // the woken particles' chunks were timed asleep
    balance_.forget();
    builder_.forget_thread_times();
  }
  if (sleeping_bodies_.empty()) asleep_.clear();
  return woke;
}

void Simulation::damp_velocities(double factor, int body) {
  if (!(factor > 0 && factor <= 1))
    throw std::invalid_argument(fmt::format("damp_velocities: factor {} is not in (0, 1]", factor));
  ParticleState& s = state_;
  const std::size_t n = s.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (body >= 0 && s.body[i] != body) continue;
    s.vx_m_per_s[i] *= factor;
    s.vy_m_per_s[i] *= factor;
    s.vz_m_per_s[i] *= factor;
  }
}

std::size_t Simulation::memory_bytes() const {
  const ParticleState& s = state_;
  std::size_t bytes = s.id.capacity() * sizeof(std::uint64_t);
  for (const auto* v : {&s.x_m, &s.y_m, &s.z_m, &s.vx_m_per_s, &s.vy_m_per_s, &s.vz_m_per_s, &s.fx_N, &s.fy_N,
                        &s.fz_N, &s.x0_m, &s.y0_m, &s.z0_m, &s.broken_energy_J})
    bytes += v->capacity() * sizeof(double);
  bytes += (s.body.capacity() + s.material.capacity()) * sizeof(std::int32_t) + s.fixed.capacity();
  bytes += bonds_.partner.capacity() * sizeof(std::uint32_t) +
           bonds_.intact_mask.capacity() * sizeof(std::uint16_t) +
           (bonds_.plastic_m.capacity() + bonds_.plastic_heat_J.capacity() + bonds_.mean_stretch.capacity() +
            bonds_.cavitation_damage_s.capacity()) *
               sizeof(double);
  bytes += neighbors_.bytes() + builder_.bytes() + balance_.bytes() + asleep_.capacity();
  bytes +=
      (energies_.pair_J.capacity() + energies_.bond_J.capacity() + energies_.min_pair_distance_m.capacity()) *
          sizeof(double) +
      energies_.closest_particle.capacity() * sizeof(std::uint32_t);
  return bytes;
}

double kinetic_energy_J(const ParticleState& s, const std::vector<double>& mass_kg,
                        const std::uint8_t* skip) {
  return deterministic_sum(s.size(), [&](std::size_t i) {
    if (skip && skip[i]) return 0.0;
    // |v|^2 with explicit fused multiply-adds, so that no compiler choice of
    // contraction can make two engines' sums of the same state differ.
    const double vx = s.vx_m_per_s[i], vy = s.vy_m_per_s[i], vz = s.vz_m_per_s[i];
    const double v2 = std::fma(vz, vz, std::fma(vy, vy, vx * vx));
    return 0.5 * mass_kg[static_cast<std::size_t>(s.material[i])] * v2;
  });
}

EnergyAudit Simulation::audit() const {
  const ParticleState& s = state_;
  const std::size_t n = s.size();
  auto mass = [&](std::size_t i) { return table_.mass_kg[static_cast<std::size_t>(s.material[i])]; };
  EnergyAudit a;
  a.time_s = measured_time_s_;
  a.kinetic_J = kinetic_energy_J(s, table_.mass_kg);
  // Chunk sums, added in chunk order: the same for any thread count.
  a.pair_J = std::accumulate(energies_.pair_J.begin(), energies_.pair_J.end(), 0.0);
  a.bond_J = std::accumulate(energies_.bond_J.begin(), energies_.bond_J.end(), 0.0);
  a.broken_J = deterministic_sum(n, [&](std::size_t i) { return s.broken_energy_J[i]; });
  a.plastic_J =
      bonds_.plastic() ? deterministic_sum(n, [&](std::size_t i) { return bonds_.plastic_heat_J[i]; }) : 0.0;
  a.total_J = a.kinetic_J + a.pair_J + a.bond_J + a.broken_J + a.plastic_J;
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
  // In id order; storage is usually in id order already, then no permutation is needed
  // (the benchmark's peak memory would otherwise include it).
  std::vector<std::uint32_t> order;
  if (!std::is_sorted(s.id.begin(), s.id.end())) {
    order.resize(s.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t a, std::uint32_t b) { return s.id[a] < s.id[b]; });
  }
  StateHash hash;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const std::size_t i = order.empty() ? k : order[k];
    hash.add(s.x_m[i], s.y_m[i], s.z_m[i], s.vx_m_per_s[i], s.vy_m_per_s[i], s.vz_m_per_s[i]);
  }
  return hash.hex();
}

}  // namespace hvisim
