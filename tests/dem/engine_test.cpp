// Physics of the engine: equilibrium lattice, the analytic two-particle bond
// oscillation, energy and momentum conservation, bond failure, determinism.
#include "dem/simulation.hpp"
#include "dem/system_builder.hpp"
#include "dem/time_step.hpp"

#include "../support/test_scenarios.hpp"

#include <gtest/gtest.h>
#include <omp.h>
#include <cmath>
#include <numbers>

namespace hvisim {
namespace {

InteractionTable one_material_table(double r0, double k, double m, double failure_strain) {
  InteractionTable t;
  t.material_count = 1;
  t.r0_m = r0;
  t.sigma_m = r0 / kLjMinimumOverSigma;
  t.epsilon_J = {k * r0 * r0 / 72};
  t.stiffness_N_per_m = {k};
  t.failure_length_m = {r0 * (1 + failure_strain)};
  t.mass_kg = {m};
  return t;
}

// Two bonded particles on the x axis, flying apart at relative speed v.
Simulation bonded_pair(double r0, double k, double m, double v, double dt, double failure_strain = 0.05) {
  ParticleState s;
  s.resize(2);
  s.id = {0, 1};
  s.x_m = {0.0, r0};
  s.x0_m = s.x_m;
  s.vx_m_per_s = {-0.5 * v, 0.5 * v};
  BondSlots bonds;
  bonds.resize(2);
  bonds.bond(0, 0, 1);
  bonds.bond(1, 0, 0);
  return Simulation(std::move(s), std::move(bonds), one_material_table(r0, k, m, failure_strain), dt, 0.3);
}

TEST(Engine, TwoParticleBondSpendsHalfAPeriodInTension) {
  const double r0 = 1e-4, k = 8e6, m = 2e-9, mu = m / 2;
  const double period = 2 * std::numbers::pi * std::sqrt(mu / k);
  const double dt = period / 4000;
  const double v = 0.01 * r0 / std::sqrt(mu / k);  // amplitude 1 % of r0: below failure
  Simulation sim = bonded_pair(r0, k, m, v, dt);
  double t_back = 0;
  double max_stretch = 0;
  for (int step = 0; step < 8000; ++step) {
    sim.step(false);
    const double r = sim.state().x_m[1] - sim.state().x_m[0];
    max_stretch = std::max(max_stretch, r - r0);
    if (r < r0) {
      t_back = sim.time_s();
      break;
    }
  }
  // Tension is pure Hooke: the pair comes back to r0 after exactly half a period.
  EXPECT_NEAR(t_back, 0.5 * period, 2 * dt);
  EXPECT_NEAR(max_stretch, v * std::sqrt(mu / k), 1e-3 * max_stretch);
  EXPECT_EQ(sim.bonds_broken(), 0u);
}

TEST(Engine, OverstretchedBondBreaksOnceAndItsEnergyIsTallied) {
  const double r0 = 1e-4, k = 8e6, m = 2e-9, mu = m / 2;
  const double v = 0.2 * r0 / std::sqrt(mu / k);  // would reach 20 % stretch; breaks at 5 %
  Simulation sim = bonded_pair(r0, k, m, v, 2e-3 * std::sqrt(mu / k));
  const double e0 = sim.audit().total_J;
  for (int step = 0; step < 400; ++step) sim.step(true);
  EXPECT_EQ(sim.bonds_broken(), 1u);
  const EnergyAudit a = sim.audit();
  EXPECT_EQ(a.bonds_intact, 0);
  EXPECT_EQ(a.bond_J, 0.0);
  // The broken-bond sink holds about 1/2 k (0.05 r0)^2 and the total is conserved: without
  // the half-kick term of the tally the break would err by F v dt / 2 = 5e-4 E here.
  EXPECT_NEAR(a.broken_J, 0.5 * k * std::pow(0.05 * r0, 2), 0.05 * a.broken_J);
  EXPECT_NEAR(a.total_J, e0, 1e-6 * e0);
  // After breaking the particles fly apart freely.
  EXPECT_GT(sim.state().x_m[1] - sim.state().x_m[0], 1.05 * r0);
}

TEST(Engine, InitialLatticeIsInEquilibrium) {
  const Scenario scenario = testing::sphere_on_plate(2e-3, 0.6e-3, 6e-3, 1000, 0.2e-3, 1e-7);
  BuiltSystem sys = build_system(scenario);
  const double k = sys.table.stiffness_N_per_m[0], r0 = sys.table.r0_m;
  ParticleState initial = sys.state;
  Simulation sim(std::move(sys.state), std::move(sys.bonds), sys.table, 1e-12, 0.3);
  double max_force = 0;
  for (std::size_t i = 0; i < sim.state().size(); ++i)
    max_force = std::max({max_force, std::abs(sim.state().fx_N[i]), std::abs(sim.state().fy_N[i]),
                          std::abs(sim.state().fz_N[i])});
  EXPECT_LT(max_force, 1e-9 * k * r0);
  EXPECT_NEAR(sim.audit().pair_J + sim.audit().bond_J, 0.0, 1e-12 * sim.audit().kinetic_J);
  EXPECT_GT(sys.bond_count, 4 * initial.size());  // 12 bonds (6 per particle) inside, fewer at surfaces
}

struct ImpactResult {
  double max_drift = 0;
  double max_momentum_error = 0;
  std::uint64_t broken = 0;
  std::uint64_t bonds = 0;
  std::string checksum;
};

ImpactResult run_impact(const Scenario& scenario, int steps_per_audit, double time_s) {
  BuiltSystem sys = build_system(scenario);
  const TimeStepChoice dt = choose_time_step(sys.table, scenario.projectile.speed_m_per_s,
                                             scenario.model.dt_safety, scenario.model.max_step_fraction);
  Simulation sim(std::move(sys.state), std::move(sys.bonds), sys.table, dt.dt_s,
                 scenario.model.skin_fraction);
  const EnergyAudit e0 = sim.audit();
  const double p0 = std::abs(e0.pz_kg_m_per_s);
  ImpactResult r;
  r.bonds = sys.bond_count;
  const auto steps = static_cast<int>(std::ceil(time_s / dt.dt_s));
  for (int step = 1; step <= steps; ++step) {
    const bool measure = step % steps_per_audit == 0 || step == steps;
    sim.step(measure);
    if (!measure) continue;
    const EnergyAudit a = sim.audit();
    r.max_drift = std::max(r.max_drift, std::abs(a.total_J - e0.total_J) / e0.total_J);
    const double dp = std::hypot(a.px_kg_m_per_s - e0.px_kg_m_per_s, a.py_kg_m_per_s - e0.py_kg_m_per_s,
                                 a.pz_kg_m_per_s - e0.pz_kg_m_per_s);
    r.max_momentum_error = std::max(r.max_momentum_error, dp / p0);
  }
  r.broken = sim.bonds_broken();
  r.checksum = state_checksum(sim.state());
  return r;
}

TEST(Engine, ElasticLowSpeedContactConservesEnergy) {
  // 50 m/s: no bond reaches 5 % strain, the contact is elastic.
  const Scenario s = testing::sphere_on_plate(1.6e-3, 0.6e-3, 4e-3, 50, 0.2e-3, 0);
  const ImpactResult r = run_impact(s, 20, 1.0e-6);
  EXPECT_EQ(r.broken, 0u);
  EXPECT_LT(r.max_drift, 1e-5);  // stated bound for an elastic contact
  EXPECT_LT(r.max_momentum_error, 1e-12);
}

TEST(Engine, FragmentingImpactConservesEnergyAndMomentum) {
  // 2 mm sphere at 5 km/s through a 0.6 mm plate, coarse (0.2 mm): bonds break.
  const Scenario s = testing::sphere_on_plate(2e-3, 0.6e-3, 6e-3, 5000, 0.2e-3, 0);
  const ImpactResult r = run_impact(s, 25, 1.0e-6);
  EXPECT_GT(r.broken, r.bonds / 50);
  EXPECT_LT(r.max_drift, 1e-3);  // the bound of the acceptance scene
  EXPECT_LT(r.max_momentum_error, 1e-9);
}

TEST(Engine, ResultsAreBitwiseIdenticalForOneAndTwoThreads) {
  const Scenario s = testing::sphere_on_plate(1.6e-3, 0.4e-3, 4e-3, 4000, 0.2e-3, 0);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const ImpactResult one = run_impact(s, 10, 0.3e-6);
  omp_set_num_threads(2);
  const ImpactResult two = run_impact(s, 10, 0.3e-6);
  omp_set_num_threads(saved);
  EXPECT_GT(one.broken, 0u);
  EXPECT_EQ(one.broken, two.broken);
  EXPECT_EQ(one.checksum, two.checksum);
}

}  // namespace
}  // namespace hvisim
