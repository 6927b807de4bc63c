// The cell-list neighbour search gives exactly the brute-force pairs, in the same order.
#include "dem/neighbor_list.hpp"

#include <gtest/gtest.h>
#include <random>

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

}  // namespace
}  // namespace hvisim
