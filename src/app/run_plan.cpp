#include "app/run_plan.hpp"

#include "dem/bond_slots.hpp"

#include <algorithm>
#include <cmath>

namespace hvisim {

double engine_bytes_per_particle() {
  // ParticleState: 16 doubles, an 8-byte id, two int32, one byte; bond slots;
  // neighbour-build scratch (reference positions, cells, buckets) and per-particle energies.
  const double state = 16 * 8 + 8 + 2 * 4 + 1;
  const double bonds = kMaxBondsPerParticle * 4;
  const double build_scratch = 3 * 8 + 3 * 8 + 4 + 2 * 4 + 4 + 8;
  const double energies = 3 * 8;
  return state + bonds + build_scratch + energies;
}

RunPlan plan_run(const Scenario& scenario, const BuiltSystem& system) {
  RunPlan plan;
  const double v = scenario.projectile.speed_m_per_s;
  plan.automatic =
      choose_time_step(system.table, v, scenario.model.dt_safety, scenario.model.max_step_fraction);
  plan.dt_explicit = scenario.run.dt_s.has_value();
  plan.dt_s = plan.dt_explicit ? *scenario.run.dt_s : plan.automatic.dt_s;
  plan.contact_time_s = system.contact_time_s;
  plan.total_time_s = plan.contact_time_s + scenario.run.end_time_s;
  plan.steps = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(plan.total_time_s / plan.dt_s)));
  plan.snapshot_every_steps =
      std::max<std::int64_t>(1, std::llround(scenario.run.snapshot_every_s / plan.dt_s));
  plan.energy_every_steps =
      scenario.run.energy_every_s > 0
          ? std::max<std::int64_t>(1, std::llround(scenario.run.energy_every_s / plan.dt_s))
          : std::max<std::int64_t>(1, plan.steps / 200);
  // Neighbour list: about 12 entries of 4 bytes per particle in the solid, plus the offset.
  const double neighbor_bytes = 12 * 4 + 8;
  plan.memory_bytes_estimate =
      static_cast<double>(system.state.size()) * (engine_bytes_per_particle() + neighbor_bytes);
  return plan;
}

}  // namespace hvisim
