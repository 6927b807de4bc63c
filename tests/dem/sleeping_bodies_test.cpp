// Sleeping bodies (simulation.hpp): a rear wall that nothing has reached is not computed,
// wakes before anything touches it, and the impact comes out the same as with it awake.
#include "../support/test_scenarios.hpp"
#include "dem/simulation.hpp"
#include "dem/system_builder.hpp"
#include "dem/time_step.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hvisim {
namespace {

using testing::tiny_whipple;

struct ImpactRun {
  std::string checksum;
  std::uint64_t broken = 0;
  double max_drift = 0;
  std::int64_t woke_at_step = -1;  // -1: never slept or never woke
  double closest_to_wall_at_wake_m = std::numeric_limits<double>::infinity();
  std::vector<double> z_m;  // final positions, in storage order
};

// Distance from the particles of other bodies to the nearest particle of `body`.
double closest_approach_m(const ParticleState& s, int body) {
  double best2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.body[i] == body) continue;
    for (std::size_t j = 0; j < s.size(); ++j) {
      if (s.body[j] != body) continue;
      const double dx = s.x_m[i] - s.x_m[j], dy = s.y_m[i] - s.y_m[j], dz = s.z_m[i] - s.z_m[j];
      best2 = std::min(best2, dx * dx + dy * dy + dz * dz);
    }
  }
  return std::sqrt(best2);
}

ImpactRun run_tiny(const Scenario& scenario, bool sleep) {
  BuiltSystem sys = build_system(scenario);
  const TimeStepChoice dt = choose_time_step(sys.table, scenario.projectile.speed_m_per_s,
                                             scenario.model.dt_safety, scenario.model.max_step_fraction);
  Simulation sim(std::move(sys.state), std::move(sys.bonds), sys.table, dt.dt_s,
                 scenario.model.skin_fraction);
  ImpactRun r;
  if (sleep) {
    const std::vector<int> sleeping = sim.let_untouched_bodies_sleep();
    EXPECT_EQ(sleeping, std::vector<int>{2});  // the rear wall; the bumper is within reach of the sphere
  }
  const double e0 = sim.audit().total_J;
  const auto steps = static_cast<int>(std::ceil(scenario.run.end_time_s / dt.dt_s));
  for (int step = 1; step <= steps; ++step) {
    const bool was_sleeping = !sim.sleeping_bodies().empty();
    sim.step(step % 50 == 0 || step == steps);
    if (was_sleeping && sim.sleeping_bodies().empty()) {
      r.woke_at_step = step;
      r.closest_to_wall_at_wake_m = closest_approach_m(sim.state(), 2);
    }
    if (step % 50 == 0 || step == steps)
      r.max_drift = std::max(r.max_drift, std::abs(sim.audit().total_J - e0) / e0);
  }
  r.checksum = state_checksum(sim.state());
  r.broken = sim.bonds_broken();
  r.z_m = sim.state().z_m;
  return r;
}

TEST(SleepingBodies, TheRearWallSleepsWakesBeforeContactAndTheImpactIsTheSame) {
  const Scenario s = tiny_whipple();
  const ImpactRun awake = run_tiny(s, false);
  const ImpactRun asleep = run_tiny(s, true);
  ASSERT_GT(asleep.woke_at_step, 0) << "the debris never reached the rear wall";
  // Woken with at least r0 + skin to spare: nothing had touched it (r0 = 0.2 mm, skin 0.06 mm).
  EXPECT_GT(asleep.closest_to_wall_at_wake_m, 0.2e-3 * 1.3);
  EXPECT_GT(awake.broken, 0u);
  // The asleep wall's forces were round-off (about 1e-19 k r0): the same bonds break, and
  // the particles end where they do with the wall awake to far below the spacing.
  EXPECT_EQ(asleep.broken, awake.broken);
  double max_dz = 0;
  for (std::size_t i = 0; i < awake.z_m.size(); ++i)
    max_dz = std::max(max_dz, std::abs(asleep.z_m[i] - awake.z_m[i]));
  EXPECT_LT(max_dz, 1e-6 * 0.2e-3) << "largest position difference " << max_dz << " m";
  EXPECT_LT(asleep.max_drift, 1e-4);
  EXPECT_NEAR(asleep.max_drift, awake.max_drift, 1e-9);
}

TEST(SleepingBodies, BodiesInReachMovingOrDisturbedStayAwake) {
  // One plate under the sphere: the plate is within reach of the projectile at the start.
  const Scenario single = testing::sphere_on_plate(1.6e-3, 0.4e-3, 4e-3, 6000, 0.2e-3, 0.1e-6);
  BuiltSystem sys = build_system(single);
  Simulation sim(std::move(sys.state), std::move(sys.bonds), sys.table, 1e-10, 0.3);
  EXPECT_TRUE(sim.let_untouched_bodies_sleep().empty());

  // A far wall whose one particle was nudged is not in its lattice: it stays awake too.
  Scenario two = tiny_whipple();
  BuiltSystem nudged = build_system(two);
  for (std::size_t i = 0; i < nudged.state.size(); ++i)
    if (nudged.state.body[i] == 2) {
      nudged.state.x_m[i] += 1e-9;
      break;
    }
  Simulation sim2(std::move(nudged.state), std::move(nudged.bonds), nudged.table, 1e-10, 0.3);
  EXPECT_TRUE(sim2.let_untouched_bodies_sleep().empty());
}

TEST(SleepingBodies, SleepersAreNotListedAndFeelNoForce) {
  BuiltSystem sys = build_system(tiny_whipple());
  Simulation sim(std::move(sys.state), std::move(sys.bonds), sys.table, 1e-10, 0.3);
  ASSERT_EQ(sim.let_untouched_bodies_sleep(), std::vector<int>{2});
  const ParticleState& s = sim.state();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.body[i] != 2) continue;
    EXPECT_EQ(sim.neighbors().count(i), 0u);
    EXPECT_EQ(s.fx_N[i], 0.0);
    EXPECT_EQ(s.fz_N[i], 0.0);
  }
  sim.step(true);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.body[i] == 2) {
      ASSERT_TRUE(s.z_m[i] == s.z0_m[i] && s.vz_m_per_s[i] == 0.0);
    }
  }
  EXPECT_NEAR(sim.wake_distance_m(), 0.2e-3 * 1.6, 1e-12);
}

}  // namespace
}  // namespace hvisim
