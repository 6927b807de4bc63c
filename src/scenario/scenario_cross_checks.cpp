// Consistency checks across the projectile, plate and model sections.
#include "scenario/scenario_cross_checks.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "core/units.hpp"
#include "scenario/scenario_limits.hpp"

namespace hvisim {
namespace {

// Width of the projectile across the shot line; 0 if its size is unknown.
double lateral_extent_m(const ProjectileSpec& projectile) {
  if (projectile.shape != ProjectileShape::cuboid) return projectile.diameter_m;
  return std::max(projectile.size_m[0], projectile.size_m[1]);
}

// Smallest edge, diameter or length of the projectile; 0 if its size is unknown.
double smallest_dimension_m(const ProjectileSpec& projectile) {
  switch (projectile.shape) {
    case ProjectileShape::sphere:
      return projectile.diameter_m;
    case ProjectileShape::cylinder:
      return std::min(projectile.diameter_m, projectile.length_m);
    case ProjectileShape::cuboid:
      return *std::min_element(projectile.size_m.begin(), projectile.size_m.end());
  }
  return 0.0;
}

std::string length_text(double value_m) { return units::format_si(value_m, units::kLength); }

}  // namespace

void check_consistency(const Scenario& scenario, const toml::table& root, Diagnostics& diagnostics) {
  check_limits(scenario, root, diagnostics);
  const double extent_m = lateral_extent_m(scenario.projectile);
  for (std::size_t i = 0; i < scenario.plates.size(); ++i) {
    const PlateSpec& plate = scenario.plates[i];
    if (extent_m > 0.0 && plate.width_m > 0.0 && extent_m >= plate.width_m)
      diagnostics.key_error(root, fmt::format("plate[{}].width", i),
                            fmt::format("the plate must be wider than the projectile, which is {} across",
                                        length_text(extent_m)));
  }

  const double spacing_m = scenario.model.spacing_m;
  if (spacing_m <= 0.0) return;
  const std::string spacing_path = root.at_path("model.spacing") ? "model.spacing" : "model.sigma";
  for (std::size_t i = 0; i < scenario.plates.size(); ++i) {
    const double thickness_m = scenario.plates[i].thickness_m;
    if (thickness_m > 0.0 && spacing_m >= thickness_m)
      diagnostics.key_error(
          root, spacing_path,
          fmt::format("the particle spacing ({}) must be smaller than the thickness of plate[{}] ({})",
                      length_text(spacing_m), i, length_text(thickness_m)));
  }
  const double smallest_m = smallest_dimension_m(scenario.projectile);
  if (smallest_m > 0.0 && spacing_m >= smallest_m)
    diagnostics.key_error(
        root, spacing_path,
        fmt::format("the particle spacing ({}) must be smaller than the projectile's smallest dimension ({})",
                    length_text(spacing_m), length_text(smallest_m)));
}

}  // namespace hvisim
