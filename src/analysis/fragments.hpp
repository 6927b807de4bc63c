// Fragments: the connected components of the intact-bond graph (optionally also joining
// particles closer than a proximity distance), and their measures.
//
// For a fragment F with particles i (mass m_i, position x_i, velocity v_i):
//   mass M = Σ m_i;  centre of mass X = Σ m_i x_i / M;  velocity V = Σ m_i v_i / M;
//   equivalent-sphere diameter d = (6 N v_p / π)^(1/3), v_p = r0³/√2 the volume per particle;
//   extents: the bounding box of the particle centres (min, max per axis);
//   origin: the mass from each body (projectile, plate 1, ...).
// Fragments are listed by decreasing mass (ties: by lowest particle index).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "io/snapshot_reader.hpp"

namespace hvisim::analysis {

struct Fragment {
  std::size_t particles = 0;
  double mass_kg = 0.0;
  std::array<double, 3> centre_m{};
  std::array<double, 3> velocity_m_per_s{};
  double diameter_m = 0.0;
  std::array<double, 3> min_m{}, max_m{};
  std::vector<double> mass_by_body_kg;  // index = body
  int main_body = 0;                    // the body that gave most of the mass
};

struct Fragments {
  std::vector<std::uint32_t> label;  // per particle: index into `list`
  std::vector<Fragment> list;        // by decreasing mass
  double total_mass_kg = 0.0;        // Σ over all particles
};

// Per-particle mass from the material index (material_mass_kg[material[i]]).
std::vector<double> particle_masses(const io::Snapshot& s, const std::vector<double>& material_mass_kg);

// Connected components: bonds of the snapshot, plus (proximity_m > 0) pairs closer than proximity_m.
// Returns a component label per particle (arbitrary but deterministic numbering).
std::vector<std::uint32_t> connected_components(const io::Snapshot& s, double proximity_m);

// Measures each component. body_count: number of bodies (for mass_by_body_kg).
Fragments measure_fragments(const io::Snapshot& s, const std::vector<std::uint32_t>& component,
                            const std::vector<double>& mass_kg, double particle_volume_m3,
                            std::size_t body_count);

// The number of fragments of at least each fragment's mass, and of at least its diameter
// (the cumulative distributions N(≥ m) and N(≥ d)), in the order of `list`.
std::vector<std::size_t> cumulative_count_by_mass(const std::vector<Fragment>& list);
std::vector<std::size_t> cumulative_count_by_diameter(const std::vector<Fragment>& list);

}  // namespace hvisim::analysis
