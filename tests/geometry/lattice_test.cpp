// Lattice generation and the layout of projectile and plates.
#include "geometry/lattice.hpp"
#include "geometry/bodies.hpp"
#include "materials/model_parameters.hpp"

#include "../support/test_scenarios.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace hvisim {
namespace {

// Number of points within (1 +- tol) r0 of p, and the closest distance.
std::pair<int, double> neighbours_of(const std::vector<Vec3>& pts, Vec3 p, double r0) {
  int count = 0;
  double closest = 1e300;
  for (const Vec3& q : pts) {
    const double d = norm(q - p);
    if (d < 1e-12 * r0) continue;
    closest = std::min(closest, d);
    if (std::abs(d - r0) < 1e-6 * r0) ++count;
  }
  return {count, closest};
}

class LatticeTest : public ::testing::TestWithParam<LatticeType> {};

TEST_P(LatticeTest, InteriorPointsHaveTwelveNeighboursAtR0) {
  const double r0 = 1.0;
  const auto pts = lattice_points_in_box(GetParam(), r0, {0, 0, 0}, {-3, -3, -3}, {3, 3, 3});
  int checked = 0;
  for (const Vec3& p : pts) {
    if (std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) > 1.5) continue;
    const auto [count, closest] = neighbours_of(pts, p, r0);
    EXPECT_EQ(count, 12);
    EXPECT_NEAR(closest, r0, 1e-12);
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST_P(LatticeTest, DensityIsOnePointPerR0CubedOverSqrt2) {
  const double r0 = 1.0, L = 20.0;
  const auto pts = lattice_points_in_box(GetParam(), r0, {0, 0, 0}, {0, 0, 0}, {L, L, L});
  const double expected = L * L * L / lattice_volume_per_particle_m3(GetParam(), r0);
  // Surface effects of a 20 r0 box are a few per cent.
  EXPECT_NEAR(static_cast<double>(pts.size()) / expected, 1.0, 0.12);
}

INSTANTIATE_TEST_SUITE_P(Lattices, LatticeTest, ::testing::Values(LatticeType::fcc, LatticeType::hcp));

TEST(Bodies, SphereVolumeAndPlateLayersMatchTheScenario) {
  const Scenario s = testing::sphere_on_plate(3e-3, 0.6e-3, 12e-3, 5000, 0.15e-3, 1e-6);
  const auto bodies = lay_out_bodies(s);
  ASSERT_EQ(bodies.size(), 2u);
  const double v_cell = lattice_volume_per_particle_m3(LatticeType::fcc, 0.15e-3);
  const double sphere_volume = std::numbers::pi / 6 * 27e-9;
  EXPECT_NEAR(static_cast<double>(bodies[0].positions_m.size()) * v_cell / sphere_volume, 1.0, 0.03);
  // 0.6 mm / (r0 / sqrt 2) = 5.66 -> 6 layers.
  EXPECT_NEAR(bodies[1].rear_z_m - bodies[1].front_z_m, 6 * 0.15e-3 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(static_cast<double>(bodies[1].positions_m.size()) * v_cell /
                  (12e-3 * 12e-3 * 6 * 0.15e-3 / std::sqrt(2.0)),
              1.0, 0.03);
}

TEST(Bodies, ProjectileStartsJustOutOfReachOfTheBumper) {
  Scenario s = testing::sphere_on_plate(2e-3, 0.5e-3, 8e-3, 3000, 0.2e-3, 1e-6);
  for (double obliquity : {0.0, 0.5}) {
    s.projectile.obliquity_rad = obliquity;
    const auto bodies = lay_out_bodies(s);
    double closest = 1e300;
    for (const Vec3& p : bodies[0].positions_m)
      for (const Vec3& q : bodies[1].positions_m) closest = std::min(closest, norm(p - q));
    EXPECT_GT(closest, 0.2e-3);
    EXPECT_LT(closest, 1.5 * 0.2e-3);
    const Vec3 v = bodies[0].velocity_m_per_s;
    EXPECT_NEAR(norm(v), 3000, 1e-9);
    EXPECT_NEAR(std::atan2(v.x, v.z), obliquity, 1e-12);
    // The projectile is aimed at the plate centre.
    Vec3 c{0, 0, 0};
    for (const Vec3& p : bodies[0].positions_m) c = c + p;
    c = (1.0 / static_cast<double>(bodies[0].positions_m.size())) * c;
    const double t_hit = (bodies[1].front_z_m - c.z) / v.z;
    EXPECT_NEAR(c.x + v.x * t_hit, 0.0, 0.2e-3);
  }
}

TEST(Bodies, ClampedEdgeFixesTheOuterRimOnly) {
  Scenario s = testing::sphere_on_plate(2e-3, 0.5e-3, 8e-3, 3000, 0.2e-3, 1e-6);
  s.plates[0].edge = PlateEdge::clamped;
  const auto bodies = lay_out_bodies(s);
  std::size_t fixed = 0;
  for (std::size_t i = 0; i < bodies[1].positions_m.size(); ++i) {
    const Vec3 p = bodies[1].positions_m[i];
    const bool rim = std::max(std::abs(p.x), std::abs(p.y)) > 4e-3 - 0.2e-3;
    EXPECT_EQ(bodies[1].fixed[i], rim ? 1 : 0);
    fixed += bodies[1].fixed[i];
  }
  EXPECT_GT(fixed, 0u);
  EXPECT_EQ(std::count(bodies[0].fixed.begin(), bodies[0].fixed.end(), 1), 0);
}

}  // namespace
}  // namespace hvisim
