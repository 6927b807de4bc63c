// The optimised force pass against the unoptimised reference, broken bonds that
// still repel, the chunk energies and closest pairs, the fused closing half kick,
// and independence of the thread count.
#include "dem/forces.hpp"
#include "dem/bond_pairs.hpp"
#include "dem/interactions.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/system_builder.hpp"
#include "geometry/lattice.hpp"
#include "materials/model_parameters.hpp"

#include <gtest/gtest.h>
#include <omp.h>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace hvisim {
namespace {

constexpr double kR0 = 1e-4;
constexpr double kFailureStrain = 0.05;
constexpr double kSkin = 0.3;

// Two materials (different k, epsilon and mass), so that the contact loop has to
// use the mixed epsilon_ab = sqrt(eps_a eps_b) between the two bodies.
InteractionTable two_material_table() {
  InteractionTable t;
  t.material_count = 2;
  t.r0_m = kR0;
  t.sigma_m = kR0 / kLjMinimumOverSigma;
  t.list_cutoff_m = kR0 * (1 + kSkin);
  const double k[2] = {8e6, 5e6};
  const double m[2] = {2e-9, 3e-9};
  for (int a = 0; a < 2; ++a) {
    t.stiffness_N_per_m.push_back(k[a]);
    t.failure_length_m.push_back(kR0 * (1 + kFailureStrain));
    t.mass_kg.push_back(m[a]);
  }
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      t.epsilon_J.push_back(std::sqrt(k[a] * kR0 * kR0 / 72 * k[b] * kR0 * kR0 / 72));
  return t;
}

double distance_sq(const ParticleState& s, std::size_t i, std::size_t j) {
  const double dx = s.x_m[i] - s.x_m[j], dy = s.y_m[i] - s.y_m[j], dz = s.z_m[i] - s.z_m[j];
  return dx * dx + dy * dy + dz * dz;
}

// Clears the bond i-j on both sides (the partners stay in their slots).
void break_bond(BondSlots& bonds, std::size_t i, std::size_t j) {
  for (auto [a, b] : {std::pair{i, j}, std::pair{j, i}})
    for (int s = 0; s < kMaxBondsPerParticle; ++s)
      if (bonds.of(a)[s] == b)
        bonds.intact_mask[a] = static_cast<std::uint16_t>(bonds.intact_mask[a] & ~(1u << s));
}

struct Block {
  ParticleState state;
  BondSlots bonds;
  InteractionTable table = two_material_table();
  std::size_t close_a = 0, close_b = 0;  // the pair pushed to 0.6 r0: the closest of the block
};

// About 2,600 particles: two FCC slabs of different materials, the second
// continuing the lattice of the first (so their touching layers are contacts at
// r0, not bonds), bonded at t = 0, then every coordinate perturbed by up to
// +-8 % r0 (fixed seed). One pair is pushed to 0.6 r0 (the unique closest pair).
// Bonds stretched to within 1 % of the failure length are cleared first (the
// reference has no failure), and then a few random compressed or stretched
// bonds are cleared as well: broken bonds whose partners stay in the slots.
Block perturbed_block() {
  Block b;
  const double h = kR0 / std::sqrt(2.0);
  std::vector<BodyPoints> bodies(2);
  bodies[0].positions_m =
      lattice_points_in_box(LatticeType::fcc, kR0, {0, 0, 0}, {0, 0, 0}, {16 * h, 16 * h, 8 * h});
  bodies[1].positions_m =
      lattice_points_in_box(LatticeType::fcc, kR0, {0, 0, 0}, {0, 0, 9 * h}, {16 * h, 16 * h, 17 * h});
  for (BodyPoints& body : bodies) body.fixed.assign(body.positions_m.size(), 0);
  PlacedParticles placed = place_bodies(std::move(bodies), {0, 1}, kR0, b.table.list_cutoff_m);
  b.state = std::move(placed.state);
  b.bonds = std::move(placed.bonds);
  ParticleState& s = b.state;
  const std::size_t n = s.size();

  std::mt19937 rng(20240611u);
  std::uniform_real_distribution<double> jitter(-0.08 * kR0, 0.08 * kR0);
  for (std::size_t i = 0; i < n; ++i) {
    s.x_m[i] += jitter(rng);
    s.y_m[i] += jitter(rng);
    s.z_m[i] += jitter(rng);
  }
  // The closest pair: particle 100 and its first slot partner, at 0.6 r0 along their line.
  b.close_a = 100;
  b.close_b = b.bonds.of(100)[0];
  const double d = std::sqrt(distance_sq(s, b.close_a, b.close_b));
  const double scale = 0.6 * kR0 / d;
  s.x_m[b.close_b] = s.x_m[b.close_a] + scale * (s.x_m[b.close_b] - s.x_m[b.close_a]);
  s.y_m[b.close_b] = s.y_m[b.close_a] + scale * (s.y_m[b.close_b] - s.y_m[b.close_a]);
  s.z_m[b.close_b] = s.z_m[b.close_a] + scale * (s.z_m[b.close_b] - s.z_m[b.close_a]);

  const double near_failure_sq = std::pow(0.99 * kR0 * (1 + kFailureStrain), 2);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < kMaxBondsPerParticle; ++k) {
      const std::uint32_t j = b.bonds.of(i)[k];
      if (j != kNoBond && b.bonds.intact(i, k) && distance_sq(s, i, j) > near_failure_sq)
        break_bond(b.bonds, i, j);
    }
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  for (int c = 0; c < 60; ++c) {
    const std::size_t i = pick(rng);
    const std::uint32_t j = b.bonds.of(i)[c % kMaxBondsPerParticle];
    if (j != kNoBond) break_bond(b.bonds, i, j);
  }
  break_bond(b.bonds, b.close_a, b.close_b);  // the closest pair repels as a broken bond
  return b;
}

// The block with the generalised laws: Mie (7, 3) repulsion for material 0 and
// (6, 2) for material 1 (mixed pairs: the means), epsilon = k r0^2 / (n m), and,
// if `ductile`, ductile bonds in material 0 yielding at 0.4 % of r0 (the block's
// bonds are stretched up to 5 %, so many yield in the first pass).
// Ductile bonds in material 0, yielding at 0.4 % of r0 with hardening 0.05.
void make_material_0_ductile(Block& b) {
  b.table.ductile = {1, 0};
  b.table.yield_stretch_m = {0.004 * kR0, 0.0};
  b.table.hardening = {0.05, 0.0};
  b.bonds.enable_plasticity();
}

Block generalised_block(bool ductile) {
  Block b = perturbed_block();
  InteractionTable& t = b.table;
  const double n[2] = {7, 6}, m[2] = {3, 2};
  t.epsilon_J.clear();
  for (int a = 0; a < 2; ++a)
    for (int c = 0; c < 2; ++c) {
      t.mie_n.push_back(0.5 * (n[a] + n[c]));
      t.mie_m.push_back(0.5 * (m[a] + m[c]));
      const double eps_a = t.stiffness_N_per_m[a] * kR0 * kR0 / (n[a] * m[a]);
      const double eps_c = t.stiffness_N_per_m[c] * kR0 * kR0 / (n[c] * m[c]);
      t.epsilon_J.push_back(std::sqrt(eps_a * eps_c));
    }
  if (ductile) make_material_0_ductile(b);
  return b;
}

NeighborList contacts_of(const Block& b) {
  NeighborList list;
  NeighborListBuilder().build(b.state, b.table.list_cutoff_m, list, &b.bonds);
  return list;
}

NeighborList all_pairs_of(const Block& b) {
  NeighborList list;
  NeighborListBuilder().build(b.state, b.table.list_cutoff_m, list);
  return list;
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

TEST(Forces, PerturbedBlockHasCompressedStretchedAndBrokenSlotPairs) {
  // Guards the premise of the comparisons below: every branch of the slot loop is taken.
  const Block b = perturbed_block();
  const double r0_sq = kR0 * kR0;
  int compressed_intact = 0, stretched_intact = 0, compressed_broken = 0, stretched_broken = 0;
  for (std::size_t i = 0; i < b.state.size(); ++i)
    for (int k = 0; k < kMaxBondsPerParticle; ++k) {
      const std::uint32_t j = b.bonds.of(i)[k];
      if (j == kNoBond) continue;
      const bool compressed = distance_sq(b.state, i, j) < r0_sq;
      if (b.bonds.intact(i, k))
        ++(compressed ? compressed_intact : stretched_intact);
      else
        ++(compressed ? compressed_broken : stretched_broken);
    }
  EXPECT_GT(b.state.size(), 2000u);
  EXPECT_LT(b.state.size(), 3000u);
  EXPECT_GT(compressed_intact, 1000);
  EXPECT_GT(stretched_intact, 1000);
  EXPECT_GT(compressed_broken, 10);
  EXPECT_GT(stretched_broken, 10);
  // Contacts between the two bodies exist and some of them are compressed.
  const NeighborList contacts = contacts_of(b);
  int compressed_contacts = 0;
  for (std::size_t i = 0; i < b.state.size(); ++i)
    for (std::uint32_t k = contacts.offset[i]; k < contacts.offset[i + 1]; ++k)
      compressed_contacts += distance_sq(b.state, i, contacts.index[k]) < r0_sq;
  EXPECT_GT(compressed_contacts, 50);
}

TEST(Forces, OptimisedForcesMatchTheReferencePath) {
  Block b = perturbed_block();
  const NeighborList contacts = contacts_of(b);
  const NeighborList all_pairs = all_pairs_of(b);
  std::vector<double> rx, ry, rz;
  compute_forces_reference(b.state, b.bonds, all_pairs, b.table, rx, ry, rz);
  const std::vector<std::uint16_t> mask_before = b.bonds.intact_mask;
  const ForcePassStats stats = compute_forces(b.state, b.bonds, contacts, b.table, 0.0, nullptr);
  EXPECT_EQ(stats.cleared_slots, 0u);  // no bond is near its failure length
  EXPECT_EQ(b.bonds.intact_mask, mask_before);
  const double scale = std::max({max_abs(rx), max_abs(ry), max_abs(rz)});
  ASSERT_GT(scale, 0.0);
  // The same terms summed in another order (slots, then contacts, against the
  // list order of the reference) and the LJ force multiplied by 1/r^2 instead of
  // divided by r^2: differences of a few ulps of the largest force, far below
  // 1e-12 of it. A missing or doubled pair would differ by O(1) of its force.
  double worst = 0;
  for (std::size_t i = 0; i < b.state.size(); ++i)
    worst = std::max({worst, std::abs(b.state.fx_N[i] - rx[i]), std::abs(b.state.fy_N[i] - ry[i]),
                      std::abs(b.state.fz_N[i] - rz[i])});
  EXPECT_LE(worst, 1e-12 * scale) << "scale " << scale;
}

double worst_difference(const ParticleState& s, const std::vector<double>& rx, const std::vector<double>& ry,
                        const std::vector<double>& rz) {
  double worst = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    worst = std::max(
        {worst, std::abs(s.fx_N[i] - rx[i]), std::abs(s.fy_N[i] - ry[i]), std::abs(s.fz_N[i] - rz[i])});
  return worst;
}

TEST(Forces, GeneralisedLawsMatchTheReferencePath) {
  for (const bool ductile : {false, true}) {
    Block b = generalised_block(ductile);
    const NeighborList contacts = contacts_of(b);
    const ForcePassStats stats = compute_forces(b.state, b.bonds, contacts, b.table, 0.0, nullptr);
    EXPECT_EQ(stats.cleared_slots, 0u);
    // The pass did the plastic update; the reference uses the plastic state as it is now.
    std::vector<double> rx, ry, rz;
    compute_forces_reference(b.state, b.bonds, all_pairs_of(b), b.table, rx, ry, rz);
    const double scale = std::max({max_abs(rx), max_abs(ry), max_abs(rz)});
    ASSERT_GT(scale, 0.0);
    EXPECT_LE(worst_difference(b.state, rx, ry, rz), 1e-12 * scale) << "ductile " << ductile;
  }
}

TEST(Forces, MieBranchWithExponents12And6EqualsTheLjBranchOnBothSlotLoops) {
  Block lj = perturbed_block();
  compute_forces(lj.state, lj.bonds, contacts_of(lj), lj.table, 0.0, nullptr);
  const double scale = std::max({max_abs(lj.state.fx_N), max_abs(lj.state.fy_N), max_abs(lj.state.fz_N)});
  // Non-empty exponent tables: the Mie branch, on the vector slot loop (12 and 6 are
  // whole numbers) and on the scalar one, and the scalar contact loop either way.
  for (const SlotPath path : {SlotPath::fastest, SlotPath::scalar}) {
    Block mie = perturbed_block();
    mie.table.mie_n.assign(4, 12.0);
    mie.table.mie_m.assign(4, 6.0);
    compute_forces(mie.state, mie.bonds, contacts_of(mie), mie.table, 0.0, nullptr, nullptr, path);
    EXPECT_LE(worst_difference(mie.state, lj.state.fx_N, lj.state.fy_N, lj.state.fz_N), 1e-12 * scale);
  }
}

double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

double sum_of(const std::vector<double>& v) {
  double total = 0;
  for (double x : v) total += x;
  return total;
}

// Material 0 gets the deviatoric bond [test values]: yield 0.4 %, hardening h, and
// cavitation at 1.2 % elastic stretch, at once or after a damage time tau with exponent
// lambda. Every intact bond starts with a plastic elongation of either sign (the same
// in both slots), and with tau some damage, so that the pass flows longer and
// shorter, cavitates and breaks.
void make_material_0_deviatoric(Block& b, double hardening, double tau_s, double lambda) {
  InteractionTable& t = b.table;
  t.ductile = {1, 0};
  t.deviatoric = {1, 0};
  t.yield_stretch_m = {0.004 * kR0, 0.0};
  t.hardening = {hardening, 0.0};
  t.cavitation_stretch_m = {0.012 * kR0, 0.0};
  t.cavitation_time_s = {tau_s, 0.0};
  t.cavitation_exponent = {lambda, 0.0};
  // Dilated by 1 %: the mean stretch is then mostly positive, where bonds may flow shorter.
  for (std::size_t i = 0; i < b.state.size(); ++i) {
    b.state.x_m[i] *= 1.01;
    b.state.y_m[i] *= 1.01;
    b.state.z_m[i] *= 1.01;
  }
  b.bonds.enable_plasticity();
  if (tau_s > 0) b.bonds.enable_cavitation_damage();
  std::mt19937 rng(11u);
  std::uniform_real_distribution<double> plastic(-0.006 * kR0, 0.006 * kR0), damage(0.5 * tau_s, tau_s);
  const std::vector<std::uint32_t> pairs = intact_bond_pairs(b.bonds);
  for (std::size_t k = 0; k < pairs.size(); k += 2) {
    const std::size_t i = pairs[k], j = pairs[k + 1];
    const double p = plastic(rng), d = damage(rng);
    for (auto [a, c] : {std::pair{i, j}, std::pair{j, i}})
      for (int q = 0; q < kMaxBondsPerParticle; ++q)
        if (b.bonds.of(a)[q] == c && b.bonds.intact(a, q)) {
          const std::size_t slot = a * kMaxBondsPerParticle + static_cast<std::size_t>(q);
          b.bonds.plastic_m[slot] = p;
          if (tau_s > 0) b.bonds.cavitation_damage_s[slot] = d;
        }
  }
}

// The vector slot loops (LJ 12-6 or Mie with exponents in halves; brittle, ductile or
// deviatoric) against the scalar ones, slot by slot the same terms: forces, kicked
// velocities, energies, the plastic update and its heat, the cavitation damage, and
// the bonds that break. The particles move (velocities up to 2 % of r0 per step, which
// the heat reads), and material 0 breaks at 3 % stretch, so bonds break in the pass too.
TEST(Forces, VectorSlotLoopMatchesTheScalarLoopForEveryLaw) {
  const double dt = 1e-8;
  enum class Bond { brittle, ductile, deviatoric, deviatoric_softening_with_time, deviatoric_with_time_pow };
  for (const bool mie : {false, true})
    for (const Bond bond : {Bond::brittle, Bond::ductile, Bond::deviatoric,
                            Bond::deviatoric_softening_with_time, Bond::deviatoric_with_time_pow}) {
      const bool ductile = bond == Bond::ductile;
      Block fast = mie ? generalised_block(ductile) : perturbed_block();
      if (ductile && !mie) make_material_0_ductile(fast);
      if (bond == Bond::deviatoric) make_material_0_deviatoric(fast, 0.05, 0.0, 2.0);
      if (bond == Bond::deviatoric_softening_with_time)
        make_material_0_deviatoric(fast, -0.05, 0.5 * dt, 2.0);
      if (bond == Bond::deviatoric_with_time_pow) make_material_0_deviatoric(fast, 0.05, 0.5 * dt, 1.5);
      const bool plastic = bond != Bond::brittle;
      fast.table.failure_length_m[0] = 1.03 * kR0;
      std::mt19937 rng(7u);
      std::uniform_real_distribution<double> speed(-0.02 * kR0 / dt, 0.02 * kR0 / dt);
      for (std::size_t i = 0; i < fast.state.size(); ++i) {
        fast.state.vx_m_per_s[i] = speed(rng);
        fast.state.vy_m_per_s[i] = speed(rng);
        fast.state.vz_m_per_s[i] = speed(rng);
      }
      const Block initial = fast;
      Block scalar = fast;
      const NeighborList contacts = contacts_of(fast);
      PotentialEnergies e_fast, e_scalar;
      const ForcePassStats a = compute_forces(fast.state, fast.bonds, contacts, fast.table, 0.5 * dt, &e_fast,
                                              nullptr, SlotPath::fastest);
      const ForcePassStats b = compute_forces(scalar.state, scalar.bonds, contacts, scalar.table, 0.5 * dt,
                                              &e_scalar, nullptr, SlotPath::scalar);
      const std::string law =
          std::string(mie ? "Mie" : "LJ") + " bond " + std::to_string(static_cast<int>(bond));
      EXPECT_GT(a.cleared_slots, 50u) << law;
      EXPECT_EQ(a.cleared_slots, b.cleared_slots) << law;
      EXPECT_EQ(fast.bonds.intact_mask, scalar.bonds.intact_mask) << law;
      const ParticleState &f = fast.state, &r = scalar.state;
      const double scale = std::max({max_abs(r.fx_N), max_abs(r.fy_N), max_abs(r.fz_N)});
      // Summed in another order (4 lanes, then the lanes), and the Mie powers by products
      // either way: a few ulps of the largest force.
      EXPECT_LE(worst_difference(f, r.fx_N, r.fy_N, r.fz_N), 1e-12 * scale) << law;
      EXPECT_LE(max_abs_difference(f.vx_m_per_s, r.vx_m_per_s), 1e-12 * max_abs(r.vx_m_per_s)) << law;
      EXPECT_NEAR(sum_of(f.broken_energy_J), sum_of(r.broken_energy_J), 1e-12 * sum_of(r.broken_energy_J))
          << law;
      EXPECT_NEAR(sum_of(e_fast.pair_J), sum_of(e_scalar.pair_J), 1e-12 * sum_of(e_scalar.pair_J)) << law;
      EXPECT_NEAR(sum_of(e_fast.bond_J), sum_of(e_scalar.bond_J), 1e-12 * sum_of(e_scalar.bond_J)) << law;
      EXPECT_EQ(e_fast.closest_particle, e_scalar.closest_particle) << law;
      if (!plastic) continue;
      EXPECT_GT(max_abs(scalar.bonds.plastic_m), 0.0) << law;
      EXPECT_LE(max_abs_difference(fast.bonds.plastic_m, scalar.bonds.plastic_m), 1e-12 * kR0) << law;
      const double heat = sum_of(scalar.bonds.plastic_heat_J);
      EXPECT_GT(heat, 0.0) << law;
      EXPECT_NEAR(sum_of(fast.bonds.plastic_heat_J), heat, 1e-12 * heat) << law;
      if (bond != Bond::brittle && bond != Bond::ductile) {
        // Every branch of the deviatoric return ran: longer, shorter, down to the bound.
        const double shortest_m = deviatoric_shortest_plastic_m(scalar.table.failure_length_m[0] - kR0);
        int longer = 0, shorter = 0, at_bound = 0;
        for (std::size_t k = 0; k < scalar.bonds.plastic_m.size(); ++k) {
          const double before = initial.bonds.plastic_m[k], after = scalar.bonds.plastic_m[k];
          longer += after > before;
          shorter += after < before;
          at_bound += after == shortest_m && before != shortest_m;
        }
        EXPECT_GT(longer, 100) << law;
        EXPECT_GT(shorter, 100) << law;
        EXPECT_GT(at_bound, 0) << law;
      }
      if (!scalar.bonds.has_cavitation_damage()) continue;
      EXPECT_LE(max_abs_difference(fast.bonds.cavitation_damage_s, scalar.bonds.cavitation_damage_s),
                1e-12 * max_abs(scalar.bonds.cavitation_damage_s))
          << law;
    }
}

TEST(Forces, PlasticUpdateIsSymmetricDissipatesAndIsIdempotent) {
  Block b = generalised_block(true);
  const NeighborList contacts = contacts_of(b);
  compute_forces(b.state, b.bonds, contacts, b.table, 0.0, nullptr);
  const ParticleState& s = b.state;
  int yielded = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (int k = 0; k < kMaxBondsPerParticle; ++k) {
      const std::uint32_t j = b.bonds.of(i)[k];
      if (j == kNoBond) continue;
      const double p = b.bonds.plastic_m[i * kMaxBondsPerParticle + static_cast<std::size_t>(k)];
      if (s.material[i] != 0 || !b.bonds.intact(i, k)) {
        EXPECT_EQ(p, 0.0);  // brittle material, broken bonds: no plastic flow
        continue;
      }
      yielded += p > 0;
      // Both particles of the bond hold the same plastic elongation, bit for bit.
      for (int q = 0; q < kMaxBondsPerParticle; ++q) {
        if (b.bonds.of(j)[q] == i) {
          EXPECT_EQ(b.bonds.plastic_m[j * kMaxBondsPerParticle + static_cast<std::size_t>(q)], p);
        }
      }
    }
  EXPECT_GT(yielded, 500);
  double heat = 0;
  for (double q : b.bonds.plastic_heat_J) heat += q;
  EXPECT_GT(heat, 0.0);
  // A second pass at the same positions changes neither the forces nor the plastic state.
  const std::vector<double> fx = s.fx_N, plastic = b.bonds.plastic_m, heat_J = b.bonds.plastic_heat_J;
  compute_forces(b.state, b.bonds, contacts, b.table, 0.0, nullptr);
  EXPECT_EQ(b.bonds.plastic_m, plastic);
  EXPECT_EQ(b.bonds.plastic_heat_J, heat_J);
  EXPECT_EQ(s.fx_N, fx);
}

TEST(Forces, ReferenceWithBruteForceListEqualsReferenceWithHashedList) {
  // The reference accepts any full list: the brute-force list (same pairs, same
  // order) must give bitwise the same reference forces.
  const Block b = perturbed_block();
  std::vector<double> ax, ay, az, bx, by, bz;
  compute_forces_reference(b.state, b.bonds, all_pairs_of(b), b.table, ax, ay, az);
  compute_forces_reference(b.state, b.bonds, brute_force_neighbor_list(b.state, b.table.list_cutoff_m),
                           b.table, bx, by, bz);
  EXPECT_EQ(ax, bx);
  EXPECT_EQ(ay, by);
  EXPECT_EQ(az, bz);
}

// Two particles of material 0 on the x axis, in each other's slot 0.
struct Pair {
  ParticleState state;
  BondSlots bonds;
  InteractionTable table = two_material_table();
};

Pair slot_pair(double r_m, bool intact) {
  Pair p;
  p.state.resize(2);
  p.state.id = {0, 1};
  p.state.x_m = {0.0, r_m};
  p.bonds.resize(2);
  p.bonds.bond(0, 0, 1);
  p.bonds.bond(1, 0, 0);
  if (!intact) p.bonds.intact_mask = {0, 0};
  return p;
}

TEST(Forces, BrokenBondStillRepelsButNoLongerPulls) {
  const double eps = two_material_table().epsilon(0, 0);
  const double sigma2 = std::pow(kR0 / kLjMinimumOverSigma, 2);
  {
    Pair p = slot_pair(0.9 * kR0, false);
    const NeighborList contacts = [&] {
      NeighborList l;
      NeighborListBuilder().build(p.state, p.table.list_cutoff_m, l, &p.bonds);
      return l;
    }();
    EXPECT_TRUE(contacts.index.empty());  // the pair is a slot partner: only the slot evaluates it
    compute_forces(p.state, p.bonds, contacts, p.table, 0.0, nullptr);
    const double dx = -0.9 * kR0;  // x_0 - x_1
    const double expected = lj_repulsion(dx * dx, eps, sigma2).force_over_r * dx;
    ASSERT_LT(expected, 0.0);  // pushes particle 0 towards -x
    // One LJ term, computed with 1/r^2 multiplied instead of divided: a few ulps.
    // (A pair counted from both the slot and the list would give twice the force.)
    EXPECT_NEAR(p.state.fx_N[0], expected, 1e-14 * std::abs(expected));
    EXPECT_NEAR(p.state.fx_N[1], -expected, 1e-14 * std::abs(expected));
    EXPECT_EQ(p.state.fy_N[0], 0.0);
    EXPECT_EQ(p.state.fz_N[0], 0.0);
    EXPECT_EQ(p.bonds.intact_mask[0], 0);
  }
  {
    // Stretched by 2 %: an intact bond pulls with k (r - r0); a broken one does nothing.
    Pair broken = slot_pair(1.02 * kR0, false);
    const NeighborList empty{{0, 0, 0}, {}, broken.table.list_cutoff_m, 1};
    compute_forces(broken.state, broken.bonds, empty, broken.table, 0.0, nullptr);
    EXPECT_EQ(broken.state.fx_N[0], 0.0);
    EXPECT_EQ(broken.state.fx_N[1], 0.0);
    Pair intact = slot_pair(1.02 * kR0, true);
    compute_forces(intact.state, intact.bonds, empty, intact.table, 0.0, nullptr);
    const double k = intact.table.stiffness_N_per_m[0];
    EXPECT_NEAR(intact.state.fx_N[0], k * 0.02 * kR0, 1e-9 * k * 0.02 * kR0);  // pulled towards +x
    EXPECT_NEAR(intact.state.fx_N[1], -k * 0.02 * kR0, 1e-9 * k * 0.02 * kR0);
  }
}

TEST(Forces, ChunkEnergiesSumToThePairAndBondEnergiesAndFindTheClosestPair) {
  Block b = perturbed_block();
  const ParticleState& s = b.state;
  const std::size_t n = s.size();
  const double r0_sq = kR0 * kR0, sigma2 = b.table.sigma_m * b.table.sigma_m;
  // By hand: every unordered pair closer than r0 (bonded, broken or a contact) once,
  // every intact bond longer than r0 once; and each particle's closest compressed pair.
  double pair_J = 0, bond_J = 0;
  std::vector<double> closest_r2(n, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double r2 = distance_sq(s, i, j);
      if (r2 >= r0_sq) continue;
      pair_J += lj_repulsion(r2, b.table.epsilon(s.material[i], s.material[j]), sigma2).energy_J;
      closest_r2[i] = std::min(closest_r2[i], r2);
      closest_r2[j] = std::min(closest_r2[j], r2);
    }
  const std::vector<std::uint32_t> bonds = intact_bond_pairs(b.bonds);
  for (std::size_t k = 0; k < bonds.size(); k += 2) {
    const double r = std::sqrt(distance_sq(s, bonds[k], bonds[k + 1]));
    if (r >= kR0) bond_J += hooke_tension(r, kR0, b.table.stiffness_N_per_m[s.material[bonds[k]]]).energy_J;
  }
  ASSERT_GT(pair_J, 0.0);
  ASSERT_GT(bond_J, 0.0);

  PotentialEnergies e;
  compute_forces(b.state, b.bonds, contacts_of(b), b.table, 0.0, &e);
  const std::size_t chunks = (n + kForceChunk - 1) / kForceChunk;
  ASSERT_EQ(e.chunks(), chunks);
  ASSERT_EQ(e.bond_J.size(), chunks);
  ASSERT_EQ(e.min_pair_distance_m.size(), chunks);
  ASSERT_EQ(e.closest_particle.size(), chunks);
  double sum_pair = 0, sum_bond = 0;
  for (std::size_t c = 0; c < chunks; ++c) {
    sum_pair += e.pair_J[c];
    sum_bond += e.bond_J[c];
  }
  // Sums of a few thousand positive terms in different orders (and halves added
  // per side): relative differences of order n ulp ~ 1e-13 at most.
  EXPECT_NEAR(sum_pair, pair_J, 1e-12 * pair_J);
  EXPECT_NEAR(sum_bond, bond_J, 1e-12 * bond_J);

  // Per chunk: the closest particle lies in the chunk and has the chunk's closest pair.
  for (std::size_t c = 0; c < chunks; ++c) {
    const std::size_t begin = c * kForceChunk, end = std::min(n, begin + kForceChunk);
    double expected = std::numeric_limits<double>::infinity();
    for (std::size_t i = begin; i < end; ++i) expected = std::min(expected, closest_r2[i]);
    expected = std::sqrt(expected);
    // The same r^2 up to operation order of dx^2 + dy^2 + dz^2: a few ulps.
    EXPECT_NEAR(e.min_pair_distance_m[c], expected, 1e-14 * kR0) << "chunk " << c;
    const std::uint32_t p = e.closest_particle[c];
    EXPECT_GE(p, begin);
    EXPECT_LT(p, end);
    EXPECT_NEAR(std::sqrt(closest_r2[p]), expected, 1e-14 * kR0) << "chunk " << c;
  }
  // Over all chunks: the pair pushed to 0.6 r0.
  const auto best = std::min_element(e.min_pair_distance_m.begin(), e.min_pair_distance_m.end());
  const std::uint32_t p = e.closest_particle[static_cast<std::size_t>(best - e.min_pair_distance_m.begin())];
  EXPECT_NEAR(*best, 0.6 * kR0, 1e-12 * kR0);
  EXPECT_TRUE(p == b.close_a || p == b.close_b) << p;
}

TEST(Forces, MeasuringEnergiesDoesNotChangeTheForces) {
  // The audit steps run the measuring variant of the pass: the trajectory must not
  // depend on how often energies are recorded, so the forces are bitwise the same.
  Block a = perturbed_block();
  Block b = a;
  const NeighborList contacts = contacts_of(a);
  PotentialEnergies e;
  compute_forces(a.state, a.bonds, contacts, a.table, 0.0, nullptr);
  compute_forces(b.state, b.bonds, contacts, b.table, 0.0, &e);
  EXPECT_EQ(a.state.fx_N, b.state.fx_N);
  EXPECT_EQ(a.state.fy_N, b.state.fy_N);
  EXPECT_EQ(a.state.fz_N, b.state.fz_N);
}

TEST(Forces, ClosingHalfKickAddsHalfDtForceOverMassExceptForFixedParticles) {
  Block with_kick = perturbed_block();
  ParticleState& s = with_kick.state;
  std::mt19937 rng(7u);
  std::uniform_real_distribution<double> speed(-100.0, 100.0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.vx_m_per_s[i] = speed(rng);
    s.vy_m_per_s[i] = speed(rng);
    s.vz_m_per_s[i] = speed(rng);
    s.fixed[i] = i % 7 == 3;
  }
  Block without_kick = with_kick;
  const NeighborList contacts = contacts_of(with_kick);
  const double h = 1e-9;  // dt / 2
  compute_forces(with_kick.state, with_kick.bonds, contacts, with_kick.table, h, nullptr);
  compute_forces(without_kick.state, without_kick.bonds, contacts, without_kick.table, 0.0, nullptr);
  const ParticleState& k = with_kick.state;
  const ParticleState& u = without_kick.state;  // the velocities before the kick
  // The forces do not depend on the kick, and the pass never moves particles.
  EXPECT_EQ(k.fx_N, u.fx_N);
  EXPECT_EQ(k.fy_N, u.fy_N);
  EXPECT_EQ(k.fz_N, u.fz_N);
  EXPECT_EQ(k.x_m, u.x_m);
  EXPECT_EQ(k.broken_energy_J, u.broken_energy_J);
  double max_dv = 0;
  for (std::size_t i = 0; i < k.size(); ++i) {
    if (k.fixed[i]) {
      EXPECT_EQ(k.vx_m_per_s[i], u.vx_m_per_s[i]) << i;
      EXPECT_EQ(k.vy_m_per_s[i], u.vy_m_per_s[i]) << i;
      EXPECT_EQ(k.vz_m_per_s[i], u.vz_m_per_s[i]) << i;
      continue;
    }
    const double c = h / with_kick.table.mass_kg[static_cast<std::size_t>(k.material[i])];
    // v + (h/m) f: the same operations, one rounding each (2 ulps of |v| allow for
    // a fused multiply-add).
    EXPECT_NEAR(k.vx_m_per_s[i], u.vx_m_per_s[i] + c * u.fx_N[i],
                4e-16 * (std::abs(k.vx_m_per_s[i]) + 1e-300))
        << i;
    EXPECT_NEAR(k.vy_m_per_s[i], u.vy_m_per_s[i] + c * u.fy_N[i],
                4e-16 * (std::abs(k.vy_m_per_s[i]) + 1e-300))
        << i;
    EXPECT_NEAR(k.vz_m_per_s[i], u.vz_m_per_s[i] + c * u.fz_N[i],
                4e-16 * (std::abs(k.vz_m_per_s[i]) + 1e-300))
        << i;
    max_dv = std::max(max_dv, std::abs(k.vx_m_per_s[i] - u.vx_m_per_s[i]));
  }
  EXPECT_GT(max_dv, 1e-3);  // the kick is not negligible against the velocities
}

TEST(Forces, GeneralisedLawsAreBitwiseIdenticalForOneAndTwoThreads) {
  const int saved = omp_get_max_threads();
  Block one = generalised_block(true);
  Block two = one;
  PotentialEnergies e1, e2;
  omp_set_num_threads(1);
  compute_forces(one.state, one.bonds, contacts_of(one), one.table, 1e-9, &e1);
  omp_set_num_threads(2);
  compute_forces(two.state, two.bonds, contacts_of(two), two.table, 1e-9, &e2);
  omp_set_num_threads(saved);
  EXPECT_EQ(0, std::memcmp(one.state.fx_N.data(), two.state.fx_N.data(), one.state.size() * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(one.state.fz_N.data(), two.state.fz_N.data(), one.state.size() * sizeof(double)));
  EXPECT_EQ(one.bonds.plastic_m, two.bonds.plastic_m);
  EXPECT_EQ(one.bonds.plastic_heat_J, two.bonds.plastic_heat_J);
  EXPECT_EQ(e1.pair_J, e2.pair_J);
  EXPECT_EQ(e1.bond_J, e2.bond_J);
}

TEST(Forces, ForcesAndEnergiesAreBitwiseIdenticalForOneAndTwoThreads) {
  const int saved = omp_get_max_threads();
  Block one = perturbed_block();
  Block two = one;
  PotentialEnergies e1, e2;
  omp_set_num_threads(1);
  const NeighborList c1 = contacts_of(one);
  compute_forces(one.state, one.bonds, c1, one.table, 1e-9, &e1);
  omp_set_num_threads(2);
  const NeighborList c2 = contacts_of(two);
  compute_forces(two.state, two.bonds, c2, two.table, 1e-9, &e2);
  omp_set_num_threads(saved);
  EXPECT_EQ(c1.offset, c2.offset);
  EXPECT_EQ(c1.index, c2.index);
  // Exact equality of doubles (EXPECT_EQ on the vectors) is bitwise here: no NaNs, no signed zeros differ.
  EXPECT_EQ(0, std::memcmp(one.state.fx_N.data(), two.state.fx_N.data(), one.state.size() * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(one.state.fy_N.data(), two.state.fy_N.data(), one.state.size() * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(one.state.fz_N.data(), two.state.fz_N.data(), one.state.size() * sizeof(double)));
  EXPECT_EQ(one.state.vx_m_per_s, two.state.vx_m_per_s);
  EXPECT_EQ(e1.pair_J, e2.pair_J);
  EXPECT_EQ(e1.bond_J, e2.bond_J);
  EXPECT_EQ(e1.min_pair_distance_m, e2.min_pair_distance_m);
  EXPECT_EQ(e1.closest_particle, e2.closest_particle);
}

// Particles of a (001) face hold 8 intact bonds in their first slots and nothing in
// the last 4; the pass evaluates only their first 8 slots. Its sums must be the bits
// of the loop over all 12 slots: the same block with a broken bond to a far particle
// in slot 11 of every such particle (a broken pair beyond r0 adds nothing) takes that
// loop, and must give the same forces and energies, bit for bit.
TEST(Forces, FaceParticlesWithEmptyLastSlotsGetTheBitsOfTheTwelveSlotLoop) {
  for (const bool mie : {false, true}) {
    Block faces = mie ? generalised_block(false) : perturbed_block();
    Block padded = faces;
    const ParticleState& s = faces.state;
    std::size_t face_particles = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const std::uint32_t* p = faces.bonds.of(i);
      if (faces.bonds.intact_mask[i] != 0xff || p[8] != kNoBond || p[9] != kNoBond || p[10] != kNoBond ||
          p[11] != kNoBond)
        continue;
      ++face_particles;
      std::size_t far = 0;
      while (distance_sq(s, i, far) < 9 * kR0 * kR0) ++far;
      padded.bonds.of(i)[11] = static_cast<std::uint32_t>(far);  // broken: its intact bit stays 0
    }
    EXPECT_GT(face_particles, 40u) << (mie ? "Mie" : "LJ");
    const NeighborList contacts = contacts_of(faces);
    for (const bool measure : {false, true}) {
      Block a = faces, b = padded;
      PotentialEnergies ea, eb;
      compute_forces(a.state, a.bonds, contacts, a.table, 1e-9, measure ? &ea : nullptr);
      compute_forces(b.state, b.bonds, contacts, b.table, 1e-9, measure ? &eb : nullptr);
      const std::size_t bytes = s.size() * sizeof(double);
      EXPECT_EQ(0, std::memcmp(a.state.fx_N.data(), b.state.fx_N.data(), bytes)) << mie << measure;
      EXPECT_EQ(0, std::memcmp(a.state.fy_N.data(), b.state.fy_N.data(), bytes)) << mie << measure;
      EXPECT_EQ(0, std::memcmp(a.state.fz_N.data(), b.state.fz_N.data(), bytes)) << mie << measure;
      EXPECT_EQ(a.bonds.intact_mask, b.bonds.intact_mask);
      if (!measure) continue;
      EXPECT_EQ(ea.pair_J, eb.pair_J);
      EXPECT_EQ(ea.bond_J, eb.bond_J);
      EXPECT_EQ(ea.min_pair_distance_m, eb.min_pair_distance_m);
    }
  }
}

// The threads' ranges only move work between threads: a pass with ranges split by
// skewed chunk times (ThreadBalance) gives the bits of a pass without them.
TEST(Forces, BalancedRangesGiveTheSameBits) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(2);
  Block plain = perturbed_block();
  Block balanced = plain;
  const NeighborList contacts = contacts_of(plain);
  ThreadBalance balance;
  balance.rebalance(balanced.state.size(), nullptr);
  const std::size_t chunks = balance.ranges().chunks();
  ASSERT_GE(chunks, 4u);
  balance.chunk_seconds()[chunks - 1] = 100.0;  // the last chunk "costs" more than all others
  for (std::size_t c = 0; c + 1 < chunks; ++c) balance.chunk_seconds()[c] = 1.0;
  balance.rebalance(balanced.state.size(), nullptr);
  EXPECT_EQ(balance.ranges().first_chunk(1), chunks - 1);
  PotentialEnergies e1, e2;
  compute_forces(plain.state, plain.bonds, contacts, plain.table, 1e-9, &e1);
  compute_forces(balanced.state, balanced.bonds, contacts, balanced.table, 1e-9, &e2, nullptr,
                 SlotPath::fastest, MeanStretch::computed, &balance);
  omp_set_num_threads(saved);
  const std::size_t bytes = plain.state.size() * sizeof(double);
  EXPECT_EQ(0, std::memcmp(plain.state.fx_N.data(), balanced.state.fx_N.data(), bytes));
  EXPECT_EQ(0, std::memcmp(plain.state.fy_N.data(), balanced.state.fy_N.data(), bytes));
  EXPECT_EQ(0, std::memcmp(plain.state.fz_N.data(), balanced.state.fz_N.data(), bytes));
  EXPECT_EQ(plain.state.vx_m_per_s, balanced.state.vx_m_per_s);
  EXPECT_EQ(e1.pair_J, e2.pair_J);
  EXPECT_EQ(e1.bond_J, e2.bond_J);
  // The pass added a time to every chunk.
  for (std::size_t c = 0; c < chunks; ++c) EXPECT_GT(balance.chunk_seconds()[c], 0.0) << c;
}

}  // namespace
}  // namespace hvisim
