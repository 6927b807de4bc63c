// Reading a snapshot file (layout in snapshot_writer.hpp) back into memory, for the analysis and
// for tests. Files written before the bonds dataset existed read with has_bonds = false.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace hvisim::io {

// One snapshot, structure of arrays (all of length size(), in the file's row order). SI units.
struct Snapshot {
  double time_s = 0.0;
  std::int64_t step = 0;
  std::vector<std::uint64_t> id;
  std::vector<double> x_m, y_m, z_m;
  std::vector<double> vx_m_per_s, vy_m_per_s, vz_m_per_s;
  std::vector<double> x0_m, y0_m, z0_m;
  std::vector<std::int32_t> body, material, intact_bonds;
  bool has_bonds = false;            // the file has a bonds dataset
  std::vector<std::uint32_t> bonds;  // intact bonds: pairs (i, j), 2 values per bond
  std::vector<std::string> body_names, material_names;
  std::vector<double> material_mass_kg;  // empty when the file does not store it

  std::size_t size() const { return id.size(); }
  std::size_t bond_count() const { return bonds.size() / 2; }
};

// Reads a snapshot_NNNNNN.h5 file. Throws std::runtime_error naming the file and the dataset
// on any failure (missing file, missing dataset, inconsistent lengths).
Snapshot read_snapshot(const std::filesystem::path& path);

// The snapshot files of a folder (snapshot_*.h5), sorted by name (= by time).
std::vector<std::filesystem::path> list_snapshots(const std::filesystem::path& dir);

}  // namespace hvisim::io
