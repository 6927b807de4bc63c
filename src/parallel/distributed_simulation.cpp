#include "parallel/distributed_simulation.hpp"

#include "parallel/distributed_bisection.hpp"

#include "core/fault_injection.hpp"
#include "dem/deterministic_sum.hpp"
#include "dem/state_hash.hpp"
#include "dem/verlet_drift.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>

namespace hvisim::parallel {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

using Clock = std::chrono::steady_clock;
// Seconds since t; moves t to now.
double lap(Clock::time_point& t) {
  const Clock::time_point now = Clock::now();
  const double s = std::chrono::duration<double>(now - t).count();
  t = now;
  return s;
}

// The drift's speeds of the whole system, in one reduction of seven maxima:
// |v - w|^2, the velocity box's highest and its lowest negated.
DriftSpeeds over_all_ranks(const DriftSpeeds& local, const Communicator& comm) {
  const Vec3 lo = local.lowest_m_per_s, hi = local.highest_m_per_s;
  std::vector<double> m = {local.max_relative_v2, hi.x, hi.y, hi.z, -lo.x, -lo.y, -lo.z};
  comm.max(m);
  return {m[0], {-m[4], -m[5], -m[6]}, {m[1], m[2], m[3]}};
}

GhostRecord ghost_of(const ParticleRecord& r) {
  GhostRecord g{};
  g.id = r.id;
  for (int a = 0; a < 3; ++a) {
    g.x[a] = r.x[a];
    g.v[a] = r.v[a];
  }
  g.body = r.body;
  g.material = r.material;
  g.fixed = r.fixed;
  return g;
}

// Records in id order. They come nearly sorted (the particles that stay, in id
// order, then the arrivals), and are large: sort (id, index) pairs, then copy each
// once into `scratch` (kept between calls, like `records`, so that no fresh pages
// are touched at every redistribution) and swap.
void sort_by_id(std::vector<ParticleRecord>& records, std::vector<ParticleRecord>& scratch) {
  const auto by_id = [](const ParticleRecord& a, const ParticleRecord& b) { return a.id < b.id; };
  if (std::is_sorted(records.begin(), records.end(), by_id)) return;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> order(records.size());
  for (std::size_t k = 0; k < records.size(); ++k) order[k] = {records[k].id, static_cast<std::uint32_t>(k)};
  std::sort(order.begin(), order.end());
  scratch.clear();
  for (const auto& [id, k] : order) scratch.push_back(records[k]);
  records.swap(scratch);
}

// Position and velocity of a ghost, refreshed every step between rebuilds.
struct GhostMotion {
  double x[3], v[3];
};

}  // namespace

DistributedSimulation::DistributedSimulation(Communicator comm, const ParticleState& whole,
                                             const BondSlots& whole_bonds, InteractionTable table,
                                             double dt_s, double skin_fraction, std::int64_t steps_done,
                                             std::uint64_t broken_slots)
    : comm_(comm),
      table_(std::move(table)),
      dt_s_(dt_s),
      skin_m_(skin_fraction * table_.r0_m),
      measured_time_s_(static_cast<double>(steps_done) * dt_s),
      steps_(steps_done),
      broken_slots_(broken_slots) {
  table_.list_cutoff_m = table_.r0_m + skin_m_;
  double longest_bond_m = 0;
  for (double r : table_.failure_length_m) longest_bond_m = std::max(longest_bond_m, r);
  halo_m_ = std::max(table_.list_cutoff_m, longest_bond_m + skin_m_);
  for (double m : table_.mass_kg) inverse_mass_.push_back(1.0 / m);
  if (whole_bonds.particles() != whole.size())
    throw std::invalid_argument(fmt::format("DistributedSimulation: {} particles but bond slots for {}",
                                            whole.size(), whole_bonds.particles()));

  ids_are_rows_ = true;
  for (std::size_t i = 0; i < whole.size() && ids_are_rows_; ++i) ids_are_rows_ = whole.id[i] == i;
  boxes_ = bisect_domains(whole, comm_.size());
  BondSlots bonds = whole_bonds;
  if (table_.any_ductile() && !bonds.plastic()) bonds.enable_plasticity();
  if (table_.any_cavitation_damage() && !bonds.has_cavitation_damage()) bonds.enable_cavitation_damage();
  const std::vector<std::uint64_t> ids = partner_ids_of(whole, bonds);
  const DomainBox& mine = boxes_[static_cast<std::size_t>(comm_.rank())];
  std::vector<ParticleRecord>& owned = records_;
  for (std::size_t i = 0; i < whole.size(); ++i)
    if (mine.contains(whole.x_m[i], whole.y_m[i], whole.z_m[i]))
      owned.push_back(make_record(whole, bonds, ids, i));
  lay_out(owned);
  // The initial forces and energies, as Simulation's constructor computes them.
  force_pass(0.0, true);
}

ForcePassStats DistributedSimulation::force_pass(double half_dt_s, bool measure) {
  if (table_.any_deviatoric()) {
    // A ghost's bonds are not stored here: its owner computes its mean stretch.
    mean_bond_stretch(local_, bonds_, table_.r0_m);
    send_to_ghosts<double>([&](std::uint32_t i) { return bonds_.mean_stretch[i]; },
                           [&](std::uint32_t i, double e) { bonds_.mean_stretch[i] = e; });
  }
  return compute_forces(local_, bonds_, neighbors_, table_, half_dt_s, measure ? &energies_ : nullptr,
                        skip_.data(), SlotPath::fastest, MeanStretch::supplied);
}

void DistributedSimulation::owned_records(std::vector<ParticleRecord>& records) const {
  records.clear();
  for (std::size_t i = 0; i < local_.size(); ++i)
    if (!ghost_[i]) records.push_back(make_record(local_, bonds_, partner_id_, i));
}

void DistributedSimulation::lay_out(std::vector<ParticleRecord>& owned) {
  const auto ranks = static_cast<std::size_t>(comm_.size());
  const auto me = static_cast<std::size_t>(comm_.rank());
  sort_by_id(owned, record_scratch_);

  // Ghosts: each owned particle within the halo of another rank's domain is sent there.
  // Only the ranks whose boxes come within the halo of this one can be such a rank (the
  // margin keeps rounding in the box gap from leaving one out; each is tested exactly).
  const double halo2 = halo_m_ * halo_m_;
  const std::vector<int> near = ranks_within(boxes_, comm_.rank(), halo_m_ * (1 + 1e-6));
  std::vector<std::vector<GhostRecord>> ghosts_out(ranks);
  std::vector<std::vector<std::uint32_t>> sent_owned(ranks);  // index into `owned`
  for (std::size_t k = 0; k < owned.size(); ++k)
    for (const int rank : near)
      if (const auto r = static_cast<std::size_t>(rank);
          boxes_[r].distance_squared(owned[k].x[0], owned[k].x[1], owned[k].x[2]) < halo2) {
        ghosts_out[r].push_back(ghost_of(owned[k]));
        sent_owned[r].push_back(static_cast<std::uint32_t>(k));
      }
  RankBuffers out(ranks);
  for (std::size_t r = 0; r < ranks; ++r) out[r] = to_bytes(ghosts_out[r]);
  const RankBuffers in = comm_.exchange(std::move(out));
  std::vector<std::vector<GhostRecord>> ghosts_in(ranks);
  for (std::size_t r = 0; r < ranks; ++r) ghosts_in[r] = from_bytes<GhostRecord>(in[r]);

  // Owned and ghost particles together in id order: (id, source rank or -1, index there).
  struct Entry {
    std::uint64_t id;
    int from;  // -1: owned
    std::uint32_t k;
  };
  std::vector<Entry> entries;
  for (std::size_t k = 0; k < owned.size(); ++k)
    entries.push_back({owned[k].id, -1, static_cast<std::uint32_t>(k)});
  for (std::size_t r = 0; r < ranks; ++r)
    for (std::size_t k = 0; k < ghosts_in[r].size(); ++k)
      entries.push_back({ghosts_in[r][k].id, static_cast<int>(r), static_cast<std::uint32_t>(k)});
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.id < b.id; });

  const std::size_t n = entries.size();
  ParticleState& s = local_;
  s.resize(n);
  bonds_.resize(n);
  if (table_.any_ductile()) bonds_.enable_plasticity();
  if (table_.any_cavitation_damage()) bonds_.enable_cavitation_damage();
  partner_id_.assign(n * kMaxBondsPerParticle, kNoPartnerId);
  ghost_.assign(n, 0);
  owned_ = owned.size();
  std::vector<std::uint32_t> local_of_owned(owned.size());
  ghosts_received_.assign(ranks, {});
  for (std::size_t r = 0; r < ranks; ++r) ghosts_received_[r].resize(ghosts_in[r].size());
  for (std::size_t i = 0; i < n; ++i) {
    const Entry& e = entries[i];
    if (i > 0 && entries[i - 1].id == e.id)
      throw std::logic_error(fmt::format("particle {} arrived twice on rank {}", e.id, me));
    if (e.from >= 0) {
      const GhostRecord& g = ghosts_in[static_cast<std::size_t>(e.from)][e.k];
      s.id[i] = g.id;
      s.x_m[i] = s.x0_m[i] = g.x[0];
      s.y_m[i] = s.y0_m[i] = g.x[1];
      s.z_m[i] = s.z0_m[i] = g.x[2];
      s.vx_m_per_s[i] = g.v[0], s.vy_m_per_s[i] = g.v[1], s.vz_m_per_s[i] = g.v[2];
      s.body[i] = g.body;
      s.material[i] = g.material;
      s.fixed[i] = g.fixed;
      ghost_[i] = 1;
      ghosts_received_[static_cast<std::size_t>(e.from)][e.k] = static_cast<std::uint32_t>(i);
      continue;
    }
    const ParticleRecord& r = owned[e.k];
    local_of_owned[e.k] = static_cast<std::uint32_t>(i);
    store_particle(r, s, i);
    bonds_.intact_mask[i] = r.intact_mask;
    std::copy(r.partner_id, r.partner_id + kMaxBondsPerParticle,
              partner_id_.begin() + static_cast<std::ptrdiff_t>(i * kMaxBondsPerParticle));
    store_bond_state(r, bonds_, i);
  }
  ghosts_sent_.assign(ranks, {});
  for (std::size_t r = 0; r < ranks; ++r)
    for (std::uint32_t k : sent_owned[r]) ghosts_sent_[r].push_back(local_of_owned[k]);

  index_of_id_.build(s.id);
  // Bond partners from ids to local indices. A partner beyond the halo can only be
  // the partner of a broken bond (header): its slot stays empty here.
  for (std::size_t i = 0; i < n; ++i) {
    if (ghost_[i]) continue;
    std::uint32_t* slot = bonds_.of(i);
    for (int b = 0; b < kMaxBondsPerParticle; ++b) {
      const std::uint64_t id = partner_id_[i * kMaxBondsPerParticle + static_cast<std::size_t>(b)];
      if (id == kNoPartnerId) continue;
      const std::uint32_t j = index_of_id_.find(id);
      if (j != IdIndex::kAbsent) {
        slot[b] = j;
      } else if (bonds_.intact(i, b)) {
        throw std::logic_error(fmt::format("rank {}: the intact bond {}-{} reaches beyond the halo ({} m)",
                                           me, s.id[i], id, halo_m_));
      }
    }
  }
  flag_skipped();
  // The force arrays serve as the build's scratch, as in the one-process engine: the
  // force pass that follows every build overwrites them.
  builder_.build(local_, table_.list_cutoff_m, neighbors_, &bonds_, skip_.data(), nullptr, force_scratch());
  rebuild_trigger_.built();
}

void DistributedSimulation::rebalance() {
  // The owned positions only: the bisection finds the cuts by reductions
  // (distributed_bisection.hpp), with the boxes bisect_domains would cut from all of them.
  std::vector<double> x, y, z;
  x.reserve(owned_), y.reserve(owned_), z.reserve(owned_);
  for (std::size_t i = 0; i < local_.size(); ++i)
    if (!ghost_[i]) {
      x.push_back(local_.x_m[i]);
      y.push_back(local_.y_m[i]);
      z.push_back(local_.z_m[i]);
    }
  boxes_ = bisect_domains_distributed(comm_, x, y, z, comm_.size());
  ++rebalances_;
}

void DistributedSimulation::redistribute() {
  const auto ranks = static_cast<std::size_t>(comm_.size());
  const auto me = static_cast<std::size_t>(comm_.rank());
  imbalance_seen_ = imbalance();
  if (ranks > 1 && imbalance_seen_ > rebalance_threshold_) rebalance();
  // The records of the particles that stay are compacted to the front of records_.
  std::vector<ParticleRecord>& stay = records_;
  owned_records(stay);
  std::vector<std::vector<ParticleRecord>> leave(ranks);
  std::size_t kept = 0;
  for (std::size_t k = 0; k < stay.size(); ++k) {
    const ParticleRecord& r = stay[k];
    const auto owner = static_cast<std::size_t>(owner_of(boxes_, r.x[0], r.x[1], r.x[2]));
    if (owner == me)
      stay[kept++] = r;
    else
      leave[owner].push_back(r);
  }
  stay.resize(kept);
  RankBuffers out(ranks);
  for (std::size_t r = 0; r < ranks; ++r) out[r] = to_bytes(leave[r]);
  const RankBuffers in = comm_.exchange(std::move(out));
  for (std::size_t r = 0; r < ranks; ++r) {
    const std::vector<ParticleRecord> arrived = from_bytes<ParticleRecord>(in[r]);
    stay.insert(stay.end(), arrived.begin(), arrived.end());
  }
  lay_out(stay);
  ++redistributions_;
}

void DistributedSimulation::refresh_ghosts() {
  ParticleState& s = local_;
  send_to_ghosts<GhostMotion>(
      [&](std::uint32_t i) {
        return GhostMotion{{s.x_m[i], s.y_m[i], s.z_m[i]},
                           {s.vx_m_per_s[i], s.vy_m_per_s[i], s.vz_m_per_s[i]}};
      },
      [&](std::uint32_t i, const GhostMotion& m) {
        s.x_m[i] = m.x[0], s.y_m[i] = m.x[1], s.z_m[i] = m.x[2];
        s.vx_m_per_s[i] = m.v[0], s.vy_m_per_s[i] = m.v[1], s.vz_m_per_s[i] = m.v[2];
      });
}

template <class T, class Value, class Store>
void DistributedSimulation::send_to_ghosts(Value value, Store store) {
  const auto ranks = static_cast<std::size_t>(comm_.size());
  if (ranks == 1) return;
  RankBuffers out(ranks);
  std::vector<T> items;
  for (std::size_t r = 0; r < ranks; ++r) {
    items.clear();
    items.reserve(ghosts_sent_[r].size());
    for (std::uint32_t i : ghosts_sent_[r]) items.push_back(value(i));
    out[r] = to_bytes(items);
  }
  std::vector<std::size_t> expected(ranks);
  for (std::size_t r = 0; r < ranks; ++r) expected[r] = ghosts_received_[r].size() * sizeof(T);
  const RankBuffers in = comm_.exchange(std::move(out), expected);
  for (std::size_t r = 0; r < ranks; ++r) {
    const std::vector<T> received = from_bytes<T>(in[r]);
    if (received.size() != ghosts_received_[r].size())
      throw std::logic_error(fmt::format("rank {} sent {} ghost updates, {} expected", r, received.size(),
                                         ghosts_received_[r].size()));
    for (std::size_t k = 0; k < received.size(); ++k) store(ghosts_received_[r][k], received[k]);
  }
}

void DistributedSimulation::flag_skipped() {
  skip_ = ghost_;
  if (sleeping_bodies_.empty()) return;
  for (std::size_t i = 0; i < local_.size(); ++i)
    if (std::find(sleeping_bodies_.begin(), sleeping_bodies_.end(), local_.body[i]) != sleeping_bodies_.end())
      skip_[i] = 1;
}

std::vector<int> DistributedSimulation::let_untouched_bodies_sleep() {
  const ParticleState& s = local_;
  if (!sleeping_bodies_.empty()) return sleeping_bodies_;
  int local_bodies = 0;
  for (std::size_t i = 0; i < s.size(); ++i) local_bodies = std::max(local_bodies, s.body[i] + 1);
  const auto bodies = static_cast<std::size_t>(comm_.max(static_cast<double>(local_bodies)));
  if (bodies == 0) return sleeping_bodies_;
  // Per body over the owned particles, then over ranks: moving (max of flags) and the box.
  std::vector<std::uint8_t> moving(bodies, 0);
  std::vector<double> lo(3 * bodies, kInfinity), minus_hi(3 * bodies, kInfinity);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (ghost_[i]) continue;
    const auto b = static_cast<std::size_t>(s.body[i]);
    const bool still = s.vx_m_per_s[i] == 0 && s.vy_m_per_s[i] == 0 && s.vz_m_per_s[i] == 0 &&
                       s.x_m[i] == s.x0_m[i] && s.y_m[i] == s.y0_m[i] && s.z_m[i] == s.z0_m[i];
    if (!still) moving[b] = 1;
    const double p[3] = {s.x_m[i], s.y_m[i], s.z_m[i]};
    for (std::size_t a = 0; a < 3; ++a) {
      lo[3 * b + a] = std::min(lo[3 * b + a], p[a]);
      minus_hi[3 * b + a] = std::min(minus_hi[3 * b + a], -p[a]);
    }
  }
  comm_.max(moving);
  comm_.min(lo);
  comm_.min(minus_hi);
  std::vector<DomainBox> box(bodies);
  for (std::size_t b = 0; b < bodies; ++b)
    for (std::size_t a = 0; a < 3; ++a) {
      box[b].lo[a] = lo[3 * b + a];
      box[b].hi[a] = -minus_hi[3 * b + a];
    }
  // A body at rest sleeps unless a particle of another body is within the wake distance.
  const double reach2 = wake_distance_m() * wake_distance_m();
  std::vector<std::uint8_t> near(bodies, 0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (ghost_[i]) continue;
    for (std::size_t b = 0; b < bodies; ++b)
      if (static_cast<int>(b) != s.body[i] && !moving[b] &&
          box[b].distance_squared(s.x_m[i], s.y_m[i], s.z_m[i]) < reach2)
        near[b] = 1;
  }
  comm_.max(near);
  for (std::size_t b = 0; b < bodies; ++b) {
    if (moving[b] || near[b]) continue;
    sleeping_bodies_.push_back(static_cast<int>(b));
    sleeping_boxes_.push_back(box[b]);
  }
  if (sleeping_bodies_.empty()) return sleeping_bodies_;
  // Forces and energies as the stepping will see them: zero on the sleepers.
  flag_skipped();
  builder_.build(local_, table_.list_cutoff_m, neighbors_, &bonds_, skip_.data(), nullptr, force_scratch());
  rebuild_trigger_.built();
  force_pass(0.0, true);
  return sleeping_bodies_;
}

bool DistributedSimulation::wake_reached_bodies() {
  const ParticleState& s = local_;
  const std::size_t count = sleeping_bodies_.size();
  const double reach2 = wake_distance_m() * wake_distance_m();
  std::vector<std::uint8_t> reached(count, 0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (skip_[i]) continue;  // ghosts (their owners check them) and sleepers
    for (std::size_t k = 0; k < count; ++k)
      if (sleeping_boxes_[k].distance_squared(s.x_m[i], s.y_m[i], s.z_m[i]) < reach2) reached[k] = 1;
  }
  comm_.max(reached);
  bool woke = false;
  for (std::size_t k = count; k-- > 0;) {
    if (!reached[k]) continue;
    sleeping_bodies_.erase(sleeping_bodies_.begin() + static_cast<std::ptrdiff_t>(k));
    sleeping_boxes_.erase(sleeping_boxes_.begin() + static_cast<std::ptrdiff_t>(k));
    woke = true;
  }
  if (woke) flag_skipped();
  return woke;
}

void DistributedSimulation::step(bool measure) {
  // For the robustness tests: an error on the last rank alone, which the others cannot see.
  if (comm_.rank() == comm_.size() - 1 && fault_requested("rank-error", steps_ + 1))
    throw std::runtime_error(fmt::format("injected fault at step {} on rank {}", steps_ + 1, comm_.rank()));
  Clock::time_point t = Clock::now();
  const DriftSpeeds local =
      open_kick_and_drift(local_, inverse_mass_, skip_.data(), dt_s_, rebuild_trigger_.reference_m_per_s());
  phase_times_.integration_s += lap(t);
  rebuild_trigger_.add(over_all_ranks(local, comm_), dt_s_);
  const bool woke = !sleeping_bodies_.empty() && wake_reached_bodies();
  phase_times_.reductions_s += lap(t);
  if (rebuild_trigger_.due(skin_m_) || woke) {
    redistribute();  // resets the bound
    phase_times_.redistribution_s += lap(t);
  } else {
    refresh_ghosts();
    phase_times_.ghost_refresh_s += lap(t);
  }
  const ForcePassStats stats = force_pass(0.5 * dt_s_, measure);
  phase_times_.forces_s += lap(t);
  broken_slots_ += comm_.sum(stats.cleared_slots);
  phase_times_.reductions_s += lap(t);
  ++steps_;
  if (measure) measured_time_s_ = time_s();
}

EnergyAudit DistributedSimulation::audit() const {
  const ParticleState& s = local_;
  const std::size_t n = s.size();
  auto mass = [&](std::size_t i) { return table_.mass_kg[static_cast<std::size_t>(s.material[i])]; };
  auto owned = [&](std::size_t i, double value) { return ghost_[i] ? 0.0 : value; };
  EnergyAudit a;
  a.time_s = measured_time_s_;
  a.kinetic_J = comm_.sum(kinetic_energy_J(s, table_.mass_kg, ghost_.data()));
  a.pair_J = comm_.sum(std::accumulate(energies_.pair_J.begin(), energies_.pair_J.end(), 0.0));
  a.bond_J = comm_.sum(std::accumulate(energies_.bond_J.begin(), energies_.bond_J.end(), 0.0));
  a.broken_J = comm_.sum(deterministic_sum(n, [&](std::size_t i) { return owned(i, s.broken_energy_J[i]); }));
  a.plastic_J =
      bonds_.plastic()
          ? comm_.sum(deterministic_sum(n, [&](std::size_t i) { return owned(i, bonds_.plastic_heat_J[i]); }))
          : 0.0;
  a.total_J = a.kinetic_J + a.pair_J + a.bond_J + a.broken_J + a.plastic_J;
  a.px_kg_m_per_s =
      comm_.sum(deterministic_sum(n, [&](std::size_t i) { return owned(i, mass(i) * s.vx_m_per_s[i]); }));
  a.py_kg_m_per_s =
      comm_.sum(deterministic_sum(n, [&](std::size_t i) { return owned(i, mass(i) * s.vy_m_per_s[i]); }));
  a.pz_kg_m_per_s =
      comm_.sum(deterministic_sum(n, [&](std::size_t i) { return owned(i, mass(i) * s.vz_m_per_s[i]); }));
  std::int64_t slots = 0;
  for (std::size_t i = 0; i < n; ++i) slots += ghost_[i] ? 0 : bonds_.intact_count(i);
  a.bonds_intact = comm_.sum(slots) / 2;
  double closest = kInfinity;
  for (double d : energies_.min_pair_distance_m) closest = std::min(closest, d);
  closest = comm_.min(closest);
  a.min_pair_distance_m = std::isfinite(closest) ? closest : 0.0;
  return a;
}

AssembledSystem DistributedSimulation::gather() const {
  std::vector<ParticleRecord> mine;
  owned_records(mine);
  const RankBuffers all = comm_.gather(to_bytes(mine), 0);
  std::vector<ParticleRecord> records;
  for (const auto& bytes : all) {
    const std::vector<ParticleRecord> part = from_bytes<ParticleRecord>(bytes);
    records.insert(records.end(), part.begin(), part.end());
  }
  if (comm_.rank() != 0) return {};
  return assemble(std::move(records), bond_state_kinds());
}

std::string DistributedSimulation::state_checksum() const {
  struct Motion {
    std::uint64_t id;
    double x[3], v[3];
  };
  // Ids below 2^53 are exact doubles; blocks wide enough for at most 4096 rounds.
  std::uint64_t largest_id = 0;
  for (std::size_t i = 0; i < local_.size(); ++i)
    if (!ghost_[i]) largest_id = std::max(largest_id, local_.id[i]);
  const auto id_count = static_cast<std::uint64_t>(comm_.max(static_cast<double>(largest_id))) + 1;
  const std::uint64_t width = std::max<std::uint64_t>(std::uint64_t{1} << 18, (id_count + 4095) / 4096);
  StateHash hash;
  std::size_t next = 0;  // local_ is in id order: each block continues where the last one ended
  std::vector<Motion> block;
  for (std::uint64_t first = 0; first < id_count; first += width) {
    block.clear();
    for (; next < local_.size() && local_.id[next] < first + width; ++next)
      if (!ghost_[next])
        block.push_back({local_.id[next],
                         {local_.x_m[next], local_.y_m[next], local_.z_m[next]},
                         {local_.vx_m_per_s[next], local_.vy_m_per_s[next], local_.vz_m_per_s[next]}});
    const RankBuffers parts = comm_.gather(to_bytes(block), 0);
    if (comm_.rank() != 0) continue;
    std::vector<Motion> all;
    for (const auto& bytes : parts) {
      const std::vector<Motion> part = from_bytes<Motion>(bytes);
      all.insert(all.end(), part.begin(), part.end());
    }
    std::sort(all.begin(), all.end(), [](const Motion& a, const Motion& b) { return a.id < b.id; });
    for (const Motion& m : all) hash.add(m.x[0], m.x[1], m.x[2], m.v[0], m.v[1], m.v[2]);
  }
  return comm_.rank() == 0 ? hash.hex() : std::string();
}

AssembledSystem DistributedSimulation::owned_part() const {
  if (!ids_are_rows_)
    throw std::logic_error(
        "DistributedSimulation::owned_part: the particles' ids are not their storage indices");
  std::vector<ParticleRecord> mine;
  owned_records(mine);
  return assemble_part(std::move(mine), bond_state_kinds());
}

std::pair<std::uint64_t, double> DistributedSimulation::closest_pair() const {
  double local = kInfinity;
  std::uint32_t particle = 0;
  for (std::size_t c = 0; c < energies_.chunks(); ++c)
    if (energies_.min_pair_distance_m[c] < local) {
      local = energies_.min_pair_distance_m[c];
      particle = energies_.closest_particle[c];
    }
  const double closest = comm_.min(local);
  // Of the ranks that hold that distance, the smallest id (ids below 2^53 are exact doubles).
  const double id = comm_.min(
      local == closest && std::isfinite(local) ? static_cast<double>(local_.id[particle]) : kInfinity);
  return {std::isfinite(id) ? static_cast<std::uint64_t>(id) : 0, closest};
}

bool DistributedSimulation::any_non_finite() const {
  const ParticleState& s = local_;
  bool bad = false;
  for (std::size_t i = 0; i < s.size() && !bad; ++i)
    bad = !ghost_[i] && !(std::isfinite(s.x_m[i]) && std::isfinite(s.y_m[i]) && std::isfinite(s.z_m[i]) &&
                          std::isfinite(s.vx_m_per_s[i]) && std::isfinite(s.vy_m_per_s[i]) &&
                          std::isfinite(s.vz_m_per_s[i]));
  return comm_.any(bad);
}

double DistributedSimulation::imbalance() const {
  const auto largest = comm_.max(static_cast<double>(owned_));
  const auto total = static_cast<double>(comm_.sum(static_cast<std::uint64_t>(owned_)));
  return total > 0 ? largest * comm_.size() / total : 1.0;
}

}  // namespace hvisim::parallel
