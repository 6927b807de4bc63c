// The scenario: everything a run needs, in SI units, after validation.
//
// A Scenario is plain data. It is produced by load_scenario() from a TOML file
// (see scenario_loader.hpp) and consumed by the builder that lays out particles.
// Every dimensional member carries its unit in its name.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "materials/user_materials.hpp"
#include "scenario/scenario_enums.hpp"

namespace hvisim {

struct ProjectileSpec {
  ProjectileShape shape = ProjectileShape::sphere;
  double diameter_m = 0.0;                // sphere, cylinder
  double length_m = 0.0;                  // cylinder, along its own axis
  std::array<double, 3> size_m{0, 0, 0};  // cuboid edges along x, y, z (z = flight axis at pitch 0)
  std::string material;                   // canonical name of a built-in or user material
  double speed_m_per_s = 0.0;
  double obliquity_rad = 0.0;  // angle between velocity and the plate normal
  double pitch_rad = 0.0;      // tilt of the projectile's own axis from the flight direction

  friend bool operator==(const ProjectileSpec&, const ProjectileSpec&) = default;
};

struct PlateSpec {
  double thickness_m = 0.0;
  double width_m = 0.0;  // square plate, centred on the shot line
  std::string material;  // canonical name of a built-in or user material
  double gap_m = 0.0;    // free space from the previous plate's rear face
  PlateEdge edge = PlateEdge::free;

  friend bool operator==(const PlateSpec&, const PlateSpec&) = default;
};

// Model keys. Every optional override replaces the value derived from the
// material properties (materials/model_parameters.hpp) for every material.
struct ModelSpec {
  Method method = Method::dem;
  double spacing_m = 0.0;  // nearest-neighbour distance r0
  LatticeType lattice = LatticeType::fcc;
  std::optional<double> stiffness_N_per_m;  // Hooke bond constant k
  std::optional<double> epsilon_J;          // LJ well depth
  std::optional<double> sigma_m;            // LJ length; r0 = 2^(1/6) sigma
  std::optional<double> failure_strain;     // bond breaks when (r - r0)/r0 exceeds this
  BondModel bond = BondModel::brittle;
  // parameters = "auto" (the default): each material's calibrated set (k factor, exponents) where
  // it has one and no pair parameter (stiffness, epsilon, sigma, mie_n, mie_m) is given here;
  // "derived": the derivation alone; "calibrated": the set, required.
  ParameterSource parameters = ParameterSource::automatic;
  std::optional<double> yield_strain;  // ductile: the bond yields when its elastic stretch / r0 exceeds this
  std::optional<double> hardening;     // ductile: slope of the plastic branch as a fraction of k
  std::optional<double>
      cavitation_strain;  // deviatoric: the bond breaks when its elastic stretch / r0 exceeds this
  // Deviatoric, time-dependent cavitation (Tuler-Butcher form, docs/model.md section 2c): the
  // damage time of the criterion (0: the bond breaks the moment it passes the cavitation strain)
  // and its exponent.
  std::optional<double> cavitation_time_s;
  std::optional<double> cavitation_exponent;
  std::optional<double> mie_n, mie_m;  // repulsive exponents (12 and 6: the papers' LJ branch)
  std::optional<double> mass_kg;       // particle mass
  double skin_fraction = 0.3;          // Verlet skin, as a fraction of r0
  double dt_safety = 0.05;             // dt <= dt_safety * sqrt(m / k_max)
  double max_step_fraction = 0.01;     // dt <= max_step_fraction * r0 / v_max

  friend bool operator==(const ModelSpec&, const ModelSpec&) = default;
};

struct RunSpec {
  double end_time_s = 0.0;     // simulated time after first contact
  std::optional<double> dt_s;  // empty = automatic
  double snapshot_every_s = 0.0;
  double energy_every_s = 0.0;      // 0 = automatic (about 200 rows per run)
  int threads = 0;                  // 0 = OpenMP default
  double checkpoint_every_s = 0.0;  // simulated time between checkpoints; 0 = only when interrupted
  double max_energy_drift = 0.02;   // instability guard: |E - E0| / E0 above this stops the run
  bool sleep_until_reached = true;  // bodies at rest are not computed until something comes near

  friend bool operator==(const RunSpec&, const RunSpec&) = default;
};

struct OutputSpec {
  std::filesystem::path dir;  // absolute (relative paths in a file are resolved against the file's folder)

  friend bool operator==(const OutputSpec&, const OutputSpec&) = default;
};

struct Scenario {
  std::filesystem::path source_file;  // the file it was read from (empty if from a string)
  ProjectileSpec projectile;
  std::vector<PlateSpec> plates;  // in flight order; the first is the bumper
  ModelSpec model;
  RunSpec run;
  OutputSpec output;
  // The file's own materials ([[material]] tables and material_file), in the order they were read;
  // bodies name them like built-in materials.
  std::vector<UserMaterial> materials;

  friend bool operator==(const Scenario&, const Scenario&) = default;
};

}  // namespace hvisim
