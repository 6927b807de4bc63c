// analyze_snapshot: fragments first, then each measure on top of them.
#include "analysis/impact_analysis.hpp"

#include <algorithm>

namespace hvisim::analysis {
namespace {

constexpr double kStandInBondFactor = 1.05;  // bonds of a file without them: pairs within 1.05 r0

std::size_t count_distinct(const std::vector<std::uint32_t>& labels) {
  std::vector<std::uint32_t> sorted = labels;
  std::sort(sorted.begin(), sorted.end());
  return static_cast<std::size_t>(std::unique(sorted.begin(), sorted.end()) - sorted.begin());
}

}  // namespace

ImpactAnalysis analyze_snapshot(const io::Snapshot& s, const Scene& scene, const AnalysisOptions& options,
                                const EnergyRecord& record) {
  ImpactAnalysis a;
  a.time_s = s.time_s;
  a.step = s.step;
  const std::vector<double>& material_mass =
      s.material_mass_kg.empty() ? scene.material_mass_kg : s.material_mass_kg;
  const std::vector<double> mass = particle_masses(s, material_mass);
  const double r0 = scene.spacing_m;
  const double stand_in_m = s.has_bonds ? 0.0 : kStandInBondFactor * r0;
  const std::vector<std::uint32_t> bonds_only = connected_components(s, stand_in_m);
  a.bond_components = count_distinct(bonds_only);
  a.proximity_m = options.proximity_factor > 0.0 ? options.proximity_factor * r0 : 0.0;
  const std::vector<std::uint32_t> components =
      a.proximity_m > 0.0 ? connected_components(s, std::max(a.proximity_m, stand_in_m)) : bonds_only;
  const std::size_t bodies = scene.plates.size() + 1;
  a.fragments = measure_fragments(s, components, mass, scene.particle_volume_m3(), bodies);

  a.projectile = measure_projectile(s, scene, a.fragments, options.fragmented_below);
  std::int64_t projectile_intact_ends = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.body[i] == 0) projectile_intact_ends += s.intact_bonds[i];
  a.projectile_bonds_broken = scene.projectile_bonds_initial - projectile_intact_ends / 2;
  for (const PlateGeometry& plate : scene.plates)
    a.plates.push_back(measure_plate(s, scene, plate, a.fragments));

  const std::size_t bumper_main =
      !a.plates.empty() && a.plates[0].present ? a.plates[0].main_fragment : a.fragments.list.size();
  a.cloud = measure_cloud(s, scene, a.fragments, mass, bumper_main, options.significant_mass_fraction);

  a.energy.record = record;
  a.energy.kinetic_plate_J.assign(scene.plates.size(), 0.0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double e = 0.5 * mass[i] *
                     (s.vx_m_per_s[i] * s.vx_m_per_s[i] + s.vy_m_per_s[i] * s.vy_m_per_s[i] +
                      s.vz_m_per_s[i] * s.vz_m_per_s[i]);
    a.energy.kinetic_J += e;
    if (a.cloud.in_cloud[a.fragments.label[i]]) {
      a.energy.kinetic_cloud_J += e;
    } else if (s.body[i] == 0) {
      a.energy.kinetic_projectile_outside_cloud_J += e;
    } else if (static_cast<std::size_t>(s.body[i]) <= scene.plates.size()) {
      a.energy.kinetic_plate_J[static_cast<std::size_t>(s.body[i]) - 1] += e;
    }
  }
  return a;
}

}  // namespace hvisim::analysis
