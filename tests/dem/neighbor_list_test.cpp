// The cell-list neighbour search gives exactly the brute-force pairs, in the same order.
#include "dem/neighbor_list.hpp"
#include "dem/system_builder.hpp"
#include "dem/thread_ranges.hpp"
#include "geometry/lattice.hpp"

#include <gtest/gtest.h>
#include <omp.h>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace hvisim {
namespace {

ParticleState random_cloud(std::size_t n, double box_m, unsigned seed) {
  ParticleState s;
  s.resize(n);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-box_m, box_m);
  for (std::size_t i = 0; i < n; ++i) {
    s.id[i] = i;
    s.x_m[i] = u(rng);
    s.y_m[i] = u(rng);
    s.z_m[i] = 0.1 * u(rng);
  }
  return s;
}

void expect_equal_lists(const NeighborList& a, const NeighborList& b) {
  ASSERT_EQ(a.offset, b.offset);
  ASSERT_EQ(a.index, b.index);
}

TEST(NeighborList, EqualsBruteForceOnRandomPoints) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const ParticleState s = random_cloud(3000, 1e-3, seed);
    NeighborList list;
    NeighborListBuilder().build(s, 6e-5, list);
    expect_equal_lists(list, brute_force_neighbor_list(s, 6e-5));
    EXPECT_GT(list.index.size(), 100u);
  }
}

TEST(NeighborList, EqualsBruteForceOnALatticeWithFarOutliers) {
  ParticleState s;
  const double r0 = 1e-4;
  std::size_t n = 0;
  s.resize(8 * 8 * 8 + 2);
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 8; ++k, ++n) {
        s.id[n] = n;
        s.x_m[n] = i * r0;
        s.y_m[n] = j * r0;
        s.z_m[n] = k * r0;
      }
  // Two fragments far away (a spread debris cloud must not blow up the grid).
  s.id[n] = n;
  s.x_m[n] = 5.0;
  s.id[n + 1] = n + 1;
  s.x_m[n + 1] = 5.0 + 0.5 * r0;
  NeighborList list;
  NeighborListBuilder().build(s, 1.3 * r0, list);
  expect_equal_lists(list, brute_force_neighbor_list(s, 1.3 * r0));
  EXPECT_EQ(list.count(n), 1u);
  EXPECT_EQ(list.count(0), 3u);  // a corner of a simple cubic block
}

// Neighbours whose cells straddle the places where a row's three cells are not in
// consecutive buckets or do not follow as keys: the origin (cell -1 next to cell 0),
// and the wrap of the packed cell key, cell 2^20 - 1 next to cell 2^20 (which packs
// as -2^20), in x, y and z; chains of points so that each is near a cell boundary.
TEST(NeighborList, FindsNeighboursAcrossTheOriginAndTheCellKeyWrap) {
  const double radius = 1.3e-4;
  const double wrap = static_cast<double>(1ull << 20) * radius;
  ParticleState s;
  std::vector<Vec3> pts;
  for (const Vec3 centre :
       {Vec3{0, 0, 0}, Vec3{wrap, 0, 0}, Vec3{0, wrap, 0}, Vec3{0, 0, wrap}, Vec3{-wrap, 0, 0}})
    for (int k = -6; k <= 6; ++k)
      for (int axis = 0; axis < 3; ++axis) {
        Vec3 p = centre;
        const double d = 0.37 * radius * k + 0.01 * radius * axis;
        (axis == 0 ? p.x : axis == 1 ? p.y : p.z) += d;
        pts.push_back(p);
      }
  s.resize(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    s.id[i] = i;
    s.x_m[i] = pts[i].x;
    s.y_m[i] = pts[i].y;
    s.z_m[i] = pts[i].z;
  }
  NeighborList list;
  NeighborListBuilder().build(s, radius, list);
  expect_equal_lists(list, brute_force_neighbor_list(s, radius));
  // Each chain point has its chain neighbours at 0.37 r on both sides, across the boundary too.
  const std::size_t across_wrap = 13 * 3 + 6 * 3;  // centre (wrap, 0, 0), the point at the wrap in x
  EXPECT_GE(list.count(across_wrap), 2u);
}

void expect_sorted_without_self(const NeighborList& list) {
  for (std::size_t i = 0; i + 1 < list.offset.size(); ++i)
    for (std::uint32_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
      ASSERT_NE(list.index[k], i) << "particle " << i << " lists itself";
      if (k > list.offset[i]) {
        ASSERT_LT(list.index[k - 1], list.index[k]) << "list of " << i << " not sorted";
      }
    }
}

// An FCC block centred on the origin (half of it at negative coordinates) in two
// bodies, bonded at t = 0 and then perturbed by up to +-8 % r0; plus outliers: a
// bonded pair far out at negative x, a contact pair of two bodies far out at
// positive x, and a particle exactly 2^21 cells (the wrap of the packed cell key)
// away from a lattice particle, which lands in that particle's hashed cell but
// is no neighbour of it.
struct BondedCloud {
  ParticleState state;
  BondSlots bonds;
  double radius_m = 0;
};

BondedCloud perturbed_bonded_lattice() {
  const double r0 = 1e-4;
  BondedCloud c;
  c.radius_m = 1.3 * r0;
  const std::vector<Vec3> pts = lattice_points_in_box(LatticeType::fcc, r0, {0, 0, 0},
                                                      {-6 * r0, -6 * r0, -3 * r0}, {6 * r0, 6 * r0, 3 * r0});
  const std::size_t lattice = pts.size();
  ParticleState& s = c.state;
  s.resize(lattice + 5);
  for (std::size_t i = 0; i < lattice; ++i) {
    s.id[i] = i;
    s.x_m[i] = pts[i].x;
    s.y_m[i] = pts[i].y;
    s.z_m[i] = pts[i].z;
    s.body[i] = pts[i].z < 0 ? 1 : 2;  // two bodies: no bonds across z = 0
  }
  const auto put = [&](std::size_t i, double x, double y, double z, int body) {
    s.id[i] = i;
    s.x_m[i] = x;
    s.y_m[i] = y;
    s.z_m[i] = z;
    s.body[i] = body;
  };
  put(lattice + 0, -3.7, -0.2, -1.1, 3);  // a bonded pair far out, negative coordinates
  put(lattice + 1, -3.7 + 0.8 * r0, -0.2, -1.1, 3);
  put(lattice + 2, 4.1, 0.3, 0.0, 4);  // a contact pair of two bodies, far out
  put(lattice + 3, 4.1, 0.3 + 0.9 * r0, 0.0, 5);
  EXPECT_GT(bond_initial_neighbors(s, r0, c.bonds), 3 * lattice);
  std::mt19937 rng(99u);
  std::uniform_real_distribution<double> jitter(-0.08 * r0, 0.08 * r0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.x_m[i] += jitter(rng);
    s.y_m[i] += jitter(rng);
    s.z_m[i] += jitter(rng);
  }
  // Last, unperturbed: 2^21 cells of the list radius from lattice particle 0 in x (no bonds: its own body).
  put(lattice + 4, s.x_m[0] + static_cast<double>(1ull << 21) * c.radius_m, s.y_m[0], s.z_m[0], 6);
  return c;
}

TEST(NeighborList, WithSlotPartnersEqualsBruteForceExclusionOnAPerturbedBondedLattice) {
  const BondedCloud c = perturbed_bonded_lattice();
  const std::size_t n = c.state.size();
  NeighborList with_slots, without_slots;
  NeighborListBuilder builder;  // one builder for both builds: reused buffers must not leak entries
  builder.build(c.state, c.radius_m, without_slots);
  builder.build(c.state, c.radius_m, with_slots, &c.bonds);
  expect_equal_lists(with_slots, brute_force_neighbor_list(c.state, c.radius_m, &c.bonds));
  expect_equal_lists(without_slots, brute_force_neighbor_list(c.state, c.radius_m));
  expect_sorted_without_self(with_slots);
  expect_sorted_without_self(without_slots);
  // Leaving out the slot partners removes most pairs of an intact solid, but not
  // the contacts across the two bodies.
  EXPECT_LT(with_slots.index.size(), without_slots.index.size() / 4);
  EXPECT_GT(with_slots.index.size(), 100u);
  // The far bonded pair: only slot partners of each other, so no contacts.
  EXPECT_EQ(without_slots.count(n - 5), 1u);
  EXPECT_EQ(with_slots.count(n - 5), 0u);
  EXPECT_EQ(with_slots.count(n - 4), 0u);
  // The far contact pair of two bodies: listed both ways.
  ASSERT_EQ(with_slots.count(n - 3), 1u);
  EXPECT_EQ(with_slots.index[with_slots.offset[n - 3]], n - 2);
  ASSERT_EQ(with_slots.count(n - 2), 1u);
  EXPECT_EQ(with_slots.index[with_slots.offset[n - 2]], n - 3);
  // The particle in a wrapped cell has no neighbours.
  EXPECT_EQ(without_slots.count(n - 1), 0u);
  EXPECT_EQ(without_slots.builds, 1u);
  EXPECT_EQ(with_slots.builds, 1u);
}

TEST(NeighborList, BuildIsIndependentOfTheThreadCount) {
  const BondedCloud c = perturbed_bonded_lattice();
  const int saved = omp_get_max_threads();
  NeighborList one, two;
  omp_set_num_threads(1);
  NeighborListBuilder().build(c.state, c.radius_m, one, &c.bonds);
  omp_set_num_threads(2);
  NeighborListBuilder().build(c.state, c.radius_m, two, &c.bonds);
  omp_set_num_threads(saved);
  expect_equal_lists(one, two);
}

// Given no ranges, a builder splits the particles among its threads by its own time
// per chunk at the build before. Its next builds, of the same particles, with some
// skipped, after its times were forgotten, or of fewer particles (the times then no
// longer fit), give the lists of a fresh builder.
TEST(NeighborList, BuildsOnRangesTimedAtTheBuildBeforeGiveTheListsOfAFreshBuilder) {
  const BondedCloud c = perturbed_bonded_lattice();
  const std::size_t n = c.state.size();
  ASSERT_GE(ThreadRanges::chunks_for(n), 4u);  // two threads of two chunks or more
  const int saved = omp_get_max_threads();
  omp_set_num_threads(2);
  NeighborListBuilder reused;
  NeighborList first;
  reused.build(c.state, c.radius_m, first, &c.bonds);
  for (int again = 0; again < 3; ++again) {
    NeighborList list;
    reused.build(c.state, c.radius_m, list, &c.bonds);
    expect_equal_lists(list, first);
  }
  std::vector<std::uint8_t> skip(n, 0);
  std::fill(skip.begin(), skip.begin() + static_cast<std::ptrdiff_t>(n / 3), 1);
  NeighborList skipped, skipped_fresh;
  reused.build(c.state, c.radius_m, skipped, &c.bonds, skip.data());
  NeighborListBuilder().build(c.state, c.radius_m, skipped_fresh, &c.bonds, skip.data());
  expect_equal_lists(skipped, skipped_fresh);
  EXPECT_EQ(skipped.count(0), 0u);
  EXPECT_GT(skipped.count(n / 2), 0u);
  reused.forget_thread_times();
  NeighborList after_forgetting;
  reused.build(c.state, c.radius_m, after_forgetting, &c.bonds);
  expect_equal_lists(after_forgetting, first);

  ParticleState fewer;
  fewer.resize(n - 300);
  for (std::size_t i = 0; i < fewer.size(); ++i) {
    fewer.id[i] = i;
    fewer.x_m[i] = c.state.x_m[i];
    fewer.y_m[i] = c.state.y_m[i];
    fewer.z_m[i] = c.state.z_m[i];
  }
  NeighborList of_fewer;
  reused.build(fewer, c.radius_m, of_fewer);
  omp_set_num_threads(saved);
  expect_equal_lists(of_fewer, brute_force_neighbor_list(fewer, c.radius_m));
}

// A build may be lent scratch arrays (the engine lends its force arrays): the list is
// the same, and the scratch then holds the positions in some order (nothing else).
TEST(NeighborList, LentScratchGivesTheSameListAndHoldsOnlyPositions) {
  const BondedCloud c = perturbed_bonded_lattice();
  const std::size_t n = c.state.size();
  std::vector<double> x(n, std::nan("")), y(n, std::nan("")), z(n, std::nan(""));
  NeighborList lent, own;
  NeighborListBuilder lending, owning;
  lending.build(c.state, c.radius_m, lent, &c.bonds, nullptr, nullptr, {x.data(), y.data(), z.data()});
  owning.build(c.state, c.radius_m, own, &c.bonds);
  expect_equal_lists(lent, own);
  expect_equal_lists(lent, brute_force_neighbor_list(c.state, c.radius_m, &c.bonds));
  EXPECT_TRUE(std::is_permutation(x.begin(), x.end(), c.state.x_m.begin(), c.state.x_m.end()));
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_FALSE(std::isnan(y[k]) || std::isnan(z[k])) << k;
  }
  // A builder that was lent scratch holds none of its own.
  EXPECT_LT(lending.bytes() + 20 * n, owning.bytes());
}

}  // namespace
}  // namespace hvisim
