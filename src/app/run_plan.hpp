// What a run will do, computed before it starts: time step, step counts,
// output cadences and a memory estimate. `hvisim check` prints it; `hvisim run` follows it.
#pragma once

#include "dem/system_builder.hpp"
#include "dem/time_step.hpp"
#include "scenario/scenario.hpp"

#include <cstdint>

namespace hvisim {

struct RunPlan {
  TimeStepChoice automatic;  // what the automatic rule gives (also when dt is explicit)
  double dt_s = 0;           // the step used
  bool dt_explicit = false;
  double contact_time_s = 0;  // the projectile starts this long before first contact
  double total_time_s = 0;    // contact_time_s + run.end_time_s
  std::int64_t steps = 0;
  std::int64_t snapshot_every_steps = 0;
  std::int64_t energy_every_steps = 0;
  std::int64_t checkpoint_every_steps = 0;  // 0 = only when interrupted
  double memory_bytes_estimate = 0;
};

// Bytes of engine memory per particle, excluding the neighbour list (see ARCHITECTURE.md).
double engine_bytes_per_particle();

RunPlan plan_run(const Scenario& scenario, const BuiltSystem& system);

}  // namespace hvisim
