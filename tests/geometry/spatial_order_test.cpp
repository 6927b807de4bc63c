// Morton codes and the Morton order of points: bit interleaving, a stable
// permutation, cells in runs, and the rejection of a non-positive cell size.
#include "geometry/spatial_order.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace hvisim {
namespace {

TEST(SpatialOrder, MortonCodeInterleavesTheBitsWithXLowest) {
  EXPECT_EQ(morton_code(0, 0, 0), 0u);
  EXPECT_EQ(morton_code(1, 0, 0), 1u);
  EXPECT_EQ(morton_code(0, 1, 0), 2u);
  EXPECT_EQ(morton_code(0, 0, 1), 4u);
  EXPECT_EQ(morton_code(1, 1, 1), 7u);
  EXPECT_EQ(morton_code(2, 0, 0), 8u);
  EXPECT_EQ(morton_code(3, 0, 0), 9u);
  EXPECT_EQ(morton_code(0, 3, 0), 18u);
  EXPECT_EQ(morton_code(0, 0, 3), 36u);
  // All 21 bits of each axis: the low 63 bits set.
  EXPECT_EQ(morton_code(0x1fffff, 0x1fffff, 0x1fffff), (std::uint64_t{1} << 63) - 1);
  EXPECT_EQ(morton_code(0x1fffff, 0, 0), 0x1249249249249249ull);
  EXPECT_EQ(morton_code(0, 0x1fffff, 0), 0x1249249249249249ull << 1);
  EXPECT_EQ(morton_code(0, 0, 0x1fffff), 0x1249249249249249ull << 2);
  // The top bit of each axis: bit 60 (x), 61 (y), 62 (z).
  EXPECT_EQ(morton_code(1u << 20, 0, 0), std::uint64_t{1} << 60);
  EXPECT_EQ(morton_code(0, 1u << 20, 0), std::uint64_t{1} << 61);
  EXPECT_EQ(morton_code(0, 0, 1u << 20), std::uint64_t{1} << 62);
}

TEST(SpatialOrder, MortonCodeMatchesABitByBitInterleaving) {
  std::mt19937 rng(5u);
  std::uniform_int_distribution<std::uint32_t> coord(0, 0x1fffff);
  for (int n = 0; n < 1000; ++n) {
    const std::uint32_t x = coord(rng), y = coord(rng), z = coord(rng);
    std::uint64_t expected = 0;
    for (int b = 0; b < 21; ++b) {
      expected |= static_cast<std::uint64_t>((x >> b) & 1u) << (3 * b);
      expected |= static_cast<std::uint64_t>((y >> b) & 1u) << (3 * b + 1);
      expected |= static_cast<std::uint64_t>((z >> b) & 1u) << (3 * b + 2);
    }
    ASSERT_EQ(morton_code(x, y, z), expected) << x << " " << y << " " << z;
  }
}

// Random points in a box that straddles the origin, several per cell.
std::vector<Vec3> random_points(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.7, 1.3);
  std::vector<Vec3> p(n);
  for (Vec3& v : p) v = {u(rng), u(rng), 0.5 * u(rng)};
  return p;
}

std::tuple<double, double, double> cell_of(const Vec3& p, double cell_m) {
  return {std::floor(p.x / cell_m), std::floor(p.y / cell_m), std::floor(p.z / cell_m)};
}

TEST(SpatialOrder, MortonOrderIsAPermutationThatKeepsEachCellInOneRunInInputOrder) {
  const double cell = 0.25;
  const std::vector<Vec3> pts = random_points(4000, 11u);
  const std::vector<std::uint32_t> order = morton_order(pts, cell);
  ASSERT_EQ(order.size(), pts.size());
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], k) << "not a permutation";

  // Each cell appears as one contiguous run, and within the run the input order holds.
  std::set<std::tuple<double, double, double>> finished;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const auto c = cell_of(pts[order[k]], cell);
    const bool continues = k > 0 && cell_of(pts[order[k - 1]], cell) == c;
    if (continues) {
      EXPECT_LT(order[k - 1], order[k]) << "tie out of input order at " << k;
    } else {
      EXPECT_TRUE(finished.insert(c).second) << "a cell split into two runs at " << k;
    }
  }
  EXPECT_GT(finished.size(), 100u);
  EXPECT_LT(finished.size(), pts.size() / 4);  // several points per cell: ties are exercised
}

TEST(SpatialOrder, MortonOrderSortsByTheCodeOfTheCellCountedFromTheLowestCell) {
  const double cell = 0.25;
  const std::vector<Vec3> pts = random_points(2000, 12u);
  double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity()};
  for (const Vec3& p : pts) {
    lo[0] = std::min(lo[0], std::floor(p.x / cell));
    lo[1] = std::min(lo[1], std::floor(p.y / cell));
    lo[2] = std::min(lo[2], std::floor(p.z / cell));
  }
  const auto code = [&](const Vec3& p) {
    return morton_code(static_cast<std::uint32_t>(std::floor(p.x / cell) - lo[0]),
                       static_cast<std::uint32_t>(std::floor(p.y / cell) - lo[1]),
                       static_cast<std::uint32_t>(std::floor(p.z / cell) - lo[2]));
  };
  const std::vector<std::uint32_t> order = morton_order(pts, cell);
  for (std::size_t k = 1; k < order.size(); ++k) {
    const std::uint64_t a = code(pts[order[k - 1]]), b = code(pts[order[k]]);
    ASSERT_LE(a, b) << "at " << k;
    if (a == b) {
      ASSERT_LT(order[k - 1], order[k]) << "stable at " << k;
    }
  }
}

TEST(SpatialOrder, MortonOrderOfTiesAndSmallInputs) {
  EXPECT_TRUE(morton_order({}, 1.0).empty());
  EXPECT_EQ(morton_order({{5, 5, 5}}, 1.0), (std::vector<std::uint32_t>{0}));
  // All in one cell: the identity.
  const std::vector<Vec3> same_cell = {{0.1, 0.1, 0.1}, {0.9, 0.2, 0.3}, {0.5, 0.5, 0.5}, {0.0, 0.0, 0.0}};
  EXPECT_EQ(morton_order(same_cell, 1.0), (std::vector<std::uint32_t>{0, 1, 2, 3}));
  // Cells (1,0,0), (0,0,0), (0,1,0), (0,0,0), (0,0,1): codes 1, 0, 2, 0, 4.
  const std::vector<Vec3> pts = {
      {1.5, 0.5, 0.5}, {0.2, 0.2, 0.2}, {0.5, 1.5, 0.5}, {0.7, 0.7, 0.7}, {0.5, 0.5, 1.5}};
  EXPECT_EQ(morton_order(pts, 1.0), (std::vector<std::uint32_t>{1, 3, 0, 2, 4}));
  // The same shifted by -10 cells: cells count from the lowest occupied one, same order.
  std::vector<Vec3> shifted = pts;
  for (Vec3& p : shifted) p = p - Vec3{10, 10, 10};
  EXPECT_EQ(morton_order(shifted, 1.0), (std::vector<std::uint32_t>{1, 3, 0, 2, 4}));
}

TEST(SpatialOrder, MortonOrderRejectsANonPositiveCellSize) {
  const std::vector<Vec3> pts = {{0, 0, 0}, {1, 1, 1}};
  EXPECT_THROW(morton_order(pts, 0.0), std::invalid_argument);
  EXPECT_THROW(morton_order(pts, -1.0), std::invalid_argument);
  EXPECT_THROW(morton_order(pts, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(morton_order({}, 0.0), std::invalid_argument);
  EXPECT_NO_THROW(morton_order(pts, 1e-3));
}

}  // namespace
}  // namespace hvisim
