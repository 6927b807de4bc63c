// Run-size limits: particle count, simulated times, step count.
#include "scenario/scenario_limits.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace hvisim {
namespace {

double projectile_volume_m3(const ProjectileSpec& projectile) {
  const double d = projectile.diameter_m;
  switch (projectile.shape) {
    case ProjectileShape::sphere:
      return std::numbers::pi / 6.0 * d * d * d;
    case ProjectileShape::cylinder:
      return std::numbers::pi / 4.0 * d * d * projectile.length_m;
    case ProjectileShape::cuboid:
      return projectile.size_m[0] * projectile.size_m[1] * projectile.size_m[2];
  }
  return 0.0;
}

}  // namespace

double estimated_particles(const Scenario& scenario) {
  const double spacing_m = scenario.model.spacing_m;
  if (spacing_m <= 0.0) return 0.0;
  double volume_m3 = projectile_volume_m3(scenario.projectile);
  for (const PlateSpec& plate : scenario.plates)
    volume_m3 += plate.width_m * plate.width_m * plate.thickness_m;
  return std::numbers::sqrt2 * volume_m3 / (spacing_m * spacing_m * spacing_m);
}

void check_limits(const Scenario& scenario, const toml::table& root, Diagnostics& diagnostics) {
  if (const double particles = estimated_particles(scenario); particles > kMaxParticles)
    diagnostics.key_error(
        root, root.at_path("model.spacing") ? "model.spacing" : "model.sigma",
        fmt::format("the bodies would hold about {:.3g} particles, more than hvisim's limit of 2^31: use a "
                    "larger spacing or smaller bodies",
                    particles));

  const RunSpec& run = scenario.run;
  for (const auto& [key, value_s] :
       {std::pair{"run.end_time", run.end_time_s}, std::pair{"run.snapshot_every", run.snapshot_every_s},
        std::pair{"run.energy_every", run.energy_every_s}})
    if (value_s > kMaxSimulatedTime_s && root.at_path(key))
      diagnostics.key_error(root, key, fmt::format("must be at most {} s", kMaxSimulatedTime_s));

  if (run.dt_s && *run.dt_s > 0.0 && run.end_time_s > 0.0 && run.end_time_s / *run.dt_s > kMaxSteps)
    diagnostics.key_error(root, "run.dt",
                          fmt::format("end_time / dt = {:.3g} steps, more than the limit of {:.0e}",
                                      run.end_time_s / *run.dt_s, kMaxSteps));
}

}  // namespace hvisim
