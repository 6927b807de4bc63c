// The whole analysis of one snapshot: fragments, projectile, each plate, the debris cloud and
// the energy partition. Definitions are in the headers of each part and in docs/analysis.md.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "analysis/debris_cloud.hpp"
#include "analysis/fragments.hpp"
#include "analysis/plate_damage.hpp"
#include "analysis/projectile.hpp"
#include "analysis/scene.hpp"
#include "io/snapshot_reader.hpp"

namespace hvisim::analysis {

struct AnalysisOptions {
  // > 0: also join particles closer than proximity_factor · r0 (touching pieces count as one).
  double proximity_factor = 0.0;
  double significant_mass_fraction = 1e-3;  // of the cloud mass (debris_cloud.hpp)
  double fragmented_below = 0.5;            // largest projectile fragment's mass fraction (projectile.hpp)
};

// Energy terms that the snapshot does not hold (from energy.csv); NaN when unknown.
struct EnergyRecord {
  double broken_bonds_J = std::numeric_limits<double>::quiet_NaN();
  double total_J = std::numeric_limits<double>::quiet_NaN();
};

// Kinetic energy ½ Σ m v² of all particles, of the cloud, of the plates' particles outside the
// cloud (per plate), and of the projectile's particles outside the cloud.
struct EnergyPartition {
  double kinetic_J = 0.0;
  double kinetic_cloud_J = 0.0;
  std::vector<double> kinetic_plate_J;  // by plate, excluding cloud material
  double kinetic_projectile_outside_cloud_J = 0.0;
  EnergyRecord record;
};

struct ImpactAnalysis {
  double time_s = 0.0;
  std::int64_t step = 0;
  double proximity_m = 0.0;  // 0: fragments are bond components only
  std::size_t bond_components =
      0;  // number of bond-only components (equals the fragment count without proximity)
  Fragments fragments;
  ProjectileResult projectile;
  std::vector<PlateDamage> plates;  // in flight order
  DebrisCloud cloud;
  EnergyPartition energy;
  std::int64_t projectile_bonds_broken = 0;
};

// proximity: if the snapshot has no bonds dataset (older files), pairs closer than (1 + 0.05) r0
// stand in for the bonds.
ImpactAnalysis analyze_snapshot(const io::Snapshot& s, const Scene& scene, const AnalysisOptions& options,
                                const EnergyRecord& record = {});

}  // namespace hvisim::analysis
