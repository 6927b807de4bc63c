// What the analysis needs to know about a run besides its snapshots: the shot line, the
// plates' positions, the lattice spacing and the particle masses. Read from the run's
// scenario.resolved.toml ([projectile], [derived]); SI units.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace hvisim::analysis {

struct PlateGeometry {
  std::string name;
  int body = 1;            // body index in the snapshots (plates are 1, 2, ... in flight order)
  double front_z_m = 0.0;  // front face (impact side)
  double rear_z_m = 0.0;   // front + modelled thickness
  std::int64_t bonds_initial = 0;
};

struct Scene {
  double spacing_m = 0.0;  // r0, the lattice nearest-neighbour distance
  bool hcp = false;        // lattice type (else FCC)
  double impact_speed_m_per_s = 0.0;
  double obliquity_rad = 0.0;          // the velocity tilts from +z towards +x
  double projectile_diameter_m = 0.0;  // sphere/cylinder diameter, cuboid edge along x
  std::int64_t projectile_bonds_initial = 0;
  std::vector<PlateGeometry> plates;     // in flight order (plates[0] = bumper, body 1)
  std::vector<double> material_mass_kg;  // particle mass by material index

  // Unit vector of the shot line, d = (sin θ, 0, cos θ); the line passes through the origin.
  std::array<double, 3> shot_direction() const;
  // Distance between particle layers along z: r0/√2 (FCC) or r0·√(2/3) (HCP).
  double layer_spacing_m() const;
  // Volume per particle, r0³/√2 (FCC and HCP alike).
  double particle_volume_m3() const;
};

// Reads RUN_DIR/scenario.resolved.toml. Throws std::runtime_error naming the file and key.
Scene read_scene(const std::filesystem::path& resolved_toml);

}  // namespace hvisim::analysis
