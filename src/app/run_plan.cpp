#include "app/run_plan.hpp"

#include "dem/bond_slots.hpp"
#include "scenario/scenario_limits.hpp"
#include "scenario/scenario_loader.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace hvisim {
namespace {

// Steps of dt_s in duration_s, at least 1; clamped to kMaxSteps so that the conversion cannot overflow
// (a double beyond the range of int64 is undefined behaviour, in practice INT64_MIN, then 1 step).
std::int64_t steps_in(double duration_s, double dt_s) {
  return std::max<std::int64_t>(1, std::llround(std::min(duration_s / dt_s, kMaxSteps)));
}

}  // namespace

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
  const double steps = std::ceil(plan.total_time_s / plan.dt_s);
  if (!(steps <= kMaxSteps))  // also NaN
    throw ScenarioError({fmt::format(
        "{}: the run would take {:.3g} steps of {:.3g} s ({:.3g} s to first contact, then run.end_time), "
        "more than the limit of {:.0e}: check projectile.speed, run.end_time, run.dt and the model overrides",
        scenario.source_file.string(), steps, plan.dt_s, plan.contact_time_s, kMaxSteps)});
  plan.steps = std::max<std::int64_t>(1, static_cast<std::int64_t>(steps));
  plan.snapshot_every_steps = steps_in(scenario.run.snapshot_every_s, plan.dt_s);
  plan.energy_every_steps = scenario.run.energy_every_s > 0 ? steps_in(scenario.run.energy_every_s, plan.dt_s)
                                                            : std::max<std::int64_t>(1, plan.steps / 200);
  plan.checkpoint_every_steps =
      scenario.run.checkpoint_every_s > 0 ? steps_in(scenario.run.checkpoint_every_s, plan.dt_s) : 0;
  // Neighbour list: about 12 entries of 4 bytes per particle in the solid, plus the offset.
  const double neighbor_bytes = 12 * 4 + 8;
  plan.memory_bytes_estimate =
      static_cast<double>(system.state.size()) * (engine_bytes_per_particle() + neighbor_bytes);
  return plan;
}

}  // namespace hvisim
