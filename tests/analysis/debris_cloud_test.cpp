// A synthetic expanding debris cloud with a known front and radial velocity, behind an intact
// bumper: leading edge, radial expansion, length, diameter, centre-of-mass velocity by origin.
#include "analysis/debris_cloud.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/impact_analysis.hpp"
#include "synthetic.hpp"

namespace hvisim::analysis {
namespace {

constexpr double kR0 = 1e-4;

TEST(DebrisCloud, ExpandingShellHasItsFrontAndRadialVelocity) {
  io::Snapshot s;
  const double bumper_rear =
      testing::add_fcc_plate(s, kR0, 0.0, 2, 1.5e-3, 1, [](double, double) { return false; });
  // A shell of radius R around c, moving at V along z and expanding at w: v = V z + w n.
  const double radius = 1e-3, centre_z = 6e-3, v_c = 4000.0, w = 1000.0;
  const int n = 400;
  for (int k = 0; k < n; ++k) {
    // Fibonacci sphere, with the poles (k = 0, n-1) exactly on the axis.
    const double nz = 1.0 - 2.0 * k / (n - 1.0);
    const double rho = std::sqrt(std::max(0.0, 1.0 - nz * nz));
    const double phi = k * std::numbers::pi * (3.0 - std::sqrt(5.0));
    const std::array<double, 3> u{rho * std::cos(phi), rho * std::sin(phi), nz};
    testing::add_particle(s, {radius * u[0], radius * u[1], centre_z + radius * u[2]},
                          {w * u[0], w * u[1], v_c + w * u[2]}, k % 2 == 0 ? 0 : 1);
  }
  const Scene scene = testing::scene_with_plates(kR0, {{0.0, bumper_rear}});
  const ImpactAnalysis a = analyze_snapshot(s, scene, {});
  const DebrisCloud& c = a.cloud;
  ASSERT_TRUE(c.present);
  EXPECT_EQ(c.fragments, static_cast<std::size_t>(n));
  EXPECT_NEAR(c.leading_edge_velocity_m_per_s, v_c + w, 1e-9);
  EXPECT_NEAR(c.leading_edge_position_m, centre_z + radius - bumper_rear, 1e-12);
  EXPECT_NEAR(c.radial_expansion_velocity_m_per_s, w, 0.01 * w);
  EXPECT_NEAR(c.length_m, 2 * radius, 1e-12);
  EXPECT_NEAR(c.diameter_m, 2 * radius, 0.01 * radius);
  EXPECT_NEAR(c.all.velocity_m_per_s[2], v_c, 1.0);
  EXPECT_NEAR(c.projectile.mass_kg + c.bumper.mass_kg, c.all.mass_kg, 1e-12 * c.all.mass_kg);
  // The intact bumper is not cloud; the kinetic energy is all in the cloud.
  EXPECT_NEAR(a.energy.kinetic_cloud_J, a.energy.kinetic_J, 1e-12 * a.energy.kinetic_J);
}

TEST(DebrisCloud, SingleFastParticlesDoNotSetTheFront) {
  io::Snapshot s;
  const double bumper_rear =
      testing::add_fcc_plate(s, kR0, 0.0, 2, 1.5e-3, 1, [](double, double) { return false; });
  // A bonded clump of 3000 particles at 4 km/s and one loose particle far ahead at 9 km/s.
  const auto first = static_cast<std::uint32_t>(s.size());
  for (int k = 0; k < 3000; ++k) testing::add_particle(s, {0, 0, 3e-3 + k * 1e-7}, {0, 0, 4000}, 0);
  for (std::uint32_t i = first; i + 1 < s.size(); ++i) testing::bond(s, i, i + 1);
  testing::add_particle(s, {0, 0, 9e-3}, {0, 0, 9000}, 0);
  const Scene scene = testing::scene_with_plates(kR0, {{0.0, bumper_rear}});
  const DebrisCloud c = analyze_snapshot(s, scene, {}).cloud;
  EXPECT_EQ(c.fragments, 2u);
  EXPECT_EQ(c.significant_fragments, 1u);
  EXPECT_NEAR(c.leading_edge_velocity_m_per_s, 4000.0, 1e-9);
}

}  // namespace
}  // namespace hvisim::analysis
