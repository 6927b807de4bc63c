// Fragments from hand-built bond graphs: known components, masses that sum to the total,
// centre of mass and velocity, proximity grouping, cumulative counts; the bond-pair helper.
#include "analysis/fragments.hpp"

#include <gtest/gtest.h>

#include "analysis/impact_analysis.hpp"
#include "dem/bond_pairs.hpp"
#include "synthetic.hpp"

namespace hvisim::analysis {
namespace {

using testing::add_particle;
using testing::bond;

// 10 particles: chains {0,1,2}, {3,4}, {5,6,7,8}, and 9 alone; particle 5..8 of material 1 (3x mass).
io::Snapshot four_fragments() {
  io::Snapshot s;
  for (int i = 0; i < 10; ++i)
    add_particle(s, {1e-3 * i, 0, 0}, {100.0 * i, 0, 0}, i < 5 ? 0 : 1, i >= 5 && i <= 8 ? 1 : 0);
  bond(s, 0, 1);
  bond(s, 1, 2);
  bond(s, 3, 4);
  bond(s, 5, 6);
  bond(s, 6, 7);
  bond(s, 8, 7);
  return s;
}

TEST(Fragments, ComponentsOfAHandBuiltBondGraph) {
  const io::Snapshot s = four_fragments();
  const std::vector<double> masses{1e-8, 3e-8};
  const std::vector<double> m = particle_masses(s, masses);
  const Fragments f = measure_fragments(s, connected_components(s, 0.0), m, 1e-12, 2);
  ASSERT_EQ(f.list.size(), 4u);
  EXPECT_EQ(f.list[0].particles, 4u);  // 4 x 3e-8
  EXPECT_EQ(f.list[1].particles, 3u);
  EXPECT_EQ(f.list[2].particles, 2u);
  EXPECT_EQ(f.list[3].particles, 1u);
  EXPECT_DOUBLE_EQ(f.list[0].mass_kg, 12e-8);
  EXPECT_EQ(f.list[0].main_body, 1);
  EXPECT_NEAR(f.list[0].centre_m[0], 6.5e-3, 1e-15);
  EXPECT_NEAR(f.list[0].velocity_m_per_s[0], 650.0, 1e-9);
  EXPECT_NEAR(f.list[1].max_m[0] - f.list[1].min_m[0], 2e-3, 1e-15);
  EXPECT_EQ(f.label[9], 3u);
  EXPECT_EQ(f.label[0], f.label[2]);
  double sum = 0;
  for (const Fragment& g : f.list) sum += g.mass_kg;
  EXPECT_NEAR(sum, f.total_mass_kg, 1e-12 * f.total_mass_kg);
  EXPECT_NEAR(f.total_mass_kg, 6 * 1e-8 + 4 * 3e-8, 1e-20);
  // Equivalent sphere: (6 N v / pi)^(1/3).
  EXPECT_NEAR(f.list[3].diameter_m, std::cbrt(6e-12 / 3.141592653589793), 1e-12);
}

TEST(Fragments, MassesAlwaysSumToTheTotal) {
  // A random graph over 2000 particles: whatever the components, the masses add up.
  io::Snapshot s;
  std::uint32_t state = 12345;
  const auto next = [&] { return state = state * 1664525u + 1013904223u; };
  for (int i = 0; i < 2000; ++i) add_particle(s, {1e-4 * (next() % 1000), 0, 0}, {0, 0, 1}, i % 3, i % 2);
  for (int b = 0; b < 1500; ++b) bond(s, next() % 2000, next() % 2000);
  const std::vector<double> m = particle_masses(s, {1e-8, 2.5e-8});
  const Fragments f = measure_fragments(s, connected_components(s, 0.0), m, 1e-12, 3);
  double sum = 0;
  std::size_t particles = 0;
  for (const Fragment& g : f.list) {
    sum += g.mass_kg;
    particles += g.particles;
  }
  EXPECT_EQ(particles, s.size());
  EXPECT_NEAR(sum, f.total_mass_kg, 1e-12 * f.total_mass_kg);
  for (std::size_t k = 1; k < f.list.size(); ++k) EXPECT_GE(f.list[k - 1].mass_kg, f.list[k].mass_kg);
}

TEST(Fragments, ProximityJoinsTouchingUnbondedParticles) {
  io::Snapshot s;
  const double r0 = 1e-4;
  add_particle(s, {0, 0, 0}, {0, 0, 0}, 0);
  add_particle(s, {0.9 * r0, 0, 0}, {0, 0, 0}, 0);         // touching particle 0
  add_particle(s, {0.9 * r0, 1.3 * r0, 0}, {0, 0, 0}, 0);  // 1.3 r0 from particle 1
  s.has_bonds = true;
  const std::vector<double> m = particle_masses(s, {1e-8});
  EXPECT_EQ(measure_fragments(s, connected_components(s, 0.0), m, 1e-12, 1).list.size(), 3u);
  EXPECT_EQ(measure_fragments(s, connected_components(s, 1.0 * r0), m, 1e-12, 1).list.size(), 2u);
  EXPECT_EQ(measure_fragments(s, connected_components(s, 1.5 * r0), m, 1e-12, 1).list.size(), 1u);
}

TEST(Fragments, CumulativeCountsByMassAndDiameter) {
  std::vector<Fragment> list(4);
  const double mass[] = {5, 3, 3, 1};
  const double diameter[] = {2, 3, 1, 1};
  for (int k = 0; k < 4; ++k) {
    list[k].mass_kg = mass[k];
    list[k].diameter_m = diameter[k];
  }
  EXPECT_EQ(cumulative_count_by_mass(list), (std::vector<std::size_t>{1, 3, 3, 4}));
  EXPECT_EQ(cumulative_count_by_diameter(list), (std::vector<std::size_t>{2, 1, 4, 4}));
}

TEST(Fragments, ProjectileLargestPieceResidualVelocityAndHeight) {
  // Projectile: a bonded column of 7 particles along z (70 %) and 3 loose ones; one plate far away.
  io::Snapshot s;
  const double r0 = 1e-4;
  for (int i = 0; i < 7; ++i) add_particle(s, {0, 0, 0.01 + i * r0}, {0, 0, 4000}, 0);
  for (int i = 0; i < 3; ++i) add_particle(s, {1e-3 * (i + 1), 0, 0.01}, {0, 500, 3000}, 0);
  for (std::uint32_t i = 0; i + 1 < 7; ++i) bond(s, i, i + 1);
  testing::add_fcc_plate(s, r0, 0.0, 2, 6 * r0, 1, [](double, double) { return false; });
  const Scene scene = testing::scene_with_plates(r0, {{0.0, 2 * r0 / std::sqrt(2.0)}});
  const ImpactAnalysis a = analyze_snapshot(s, scene, {});
  EXPECT_NEAR(a.projectile.largest_fragment_mass_fraction, 0.7, 1e-12);
  EXPECT_FALSE(a.projectile.fragmented);
  EXPECT_NEAR(a.projectile.residual_speed_m_per_s, 4000.0, 1e-9);
  EXPECT_NEAR(a.projectile.height_m, 6 * r0 + scene.layer_spacing_m(), 1e-12);
  AnalysisOptions strict;
  strict.fragmented_below = 0.8;
  EXPECT_TRUE(analyze_snapshot(s, scene, strict).projectile.fragmented);
}

TEST(BondPairs, ListsEachIntactBondOnceWithTheLowerIndexFirst) {
  BondSlots slots;
  slots.resize(4);
  const auto link = [&](std::uint32_t i, std::uint32_t j, int si, int sj) {
    slots.bond(i, si, j);
    slots.bond(j, sj, i);
  };
  link(0, 2, 0, 0);
  link(1, 2, 0, 1);
  link(3, 0, 0, 1);
  EXPECT_EQ(intact_bond_pairs(slots), (std::vector<std::uint32_t>{0, 2, 0, 3, 1, 2}));
}

}  // namespace
}  // namespace hvisim::analysis
