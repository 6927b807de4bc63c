// Snapshot time series: one HDF5 file per snapshot plus an XDMF 3 index that
// ParaView (Xdmf3 reader) and h5py open directly.
//
// Layout of <dir>/snapshot_NNNNNN.h5 (N = frame counter of this series, from 0):
//   datasets  position, velocity, original_position (count x 3 float64, m, m/s, m),
//             id (count uint64), body, material, intact_bonds (count int32),
//             vertex_index (count int64, 0..count-1: the XDMF Polyvertex connectivity, without
//             which ParaView's Xdmf3 reader makes no cells and shows nothing);
//             bonds (bond_count x 2 uint32: the intact bonds as pairs of row indices i < j into
//             the arrays above; not referenced by the XDMF index);
//             each with a string attribute "units" ("m", "m/s" or "1").
//   root attributes  time_s (float64), step (int64), body_names and material_names
//             (1-D arrays of variable-length UTF-8 strings), format = "hvisim-snapshot",
//             format_version = 1 (int32), and material_mass_kg (float64 array, the particle
//             mass of each material) when the frame provides it.
// <dir>/snapshots.xdmf is a temporal collection of all frames written so far, with relative
// references into the .h5 files. Both kinds of file are written under a temporary name and
// renamed into place, so a reader never sees a half-written one.
//
// In a distributed run every rank writes its own particles into the same file (parallel HDF5,
// io/shared_file.hpp): row = particle id, so the file is the one a single process writes, but
// for the order of the bond rows (each rank's block of bonds follows the previous rank's).
//
// A series always starts a fresh index: snapshots left in `dir` by an earlier (crashed) process
// are not read; the first write() replaces their snapshots.xdmf and frames with the same
// number are overwritten.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "io/shared_file.hpp"

namespace hvisim::io {

// A read-only view of the particle state at one instant (structure of arrays,
// all arrays of length `count`, in the engine's storage order). SI units.
struct SnapshotFrame {
  double time_s = 0.0;
  std::int64_t step = 0;
  std::size_t count = 0;
  const std::uint64_t* id = nullptr;  // stable particle id
  const double* x_m = nullptr;        // current position
  const double* y_m = nullptr;
  const double* z_m = nullptr;
  const double* vx_m_per_s = nullptr;
  const double* vy_m_per_s = nullptr;
  const double* vz_m_per_s = nullptr;
  const double* x0_m = nullptr;  // original (t = 0) position
  const double* y0_m = nullptr;
  const double* z0_m = nullptr;
  const std::int32_t* body = nullptr;          // 0 = projectile, 1.. = plates in flight order
  const std::int32_t* material = nullptr;      // index into the series' material names
  const std::int32_t* intact_bonds = nullptr;  // bonds still intact on this particle
  // Intact bonds as bond_count pairs (i, j), i < j, of indices into the arrays above
  // (2 * bond_count values); may be null when bond_count == 0.
  const std::uint32_t* bond_pairs = nullptr;
  std::size_t bond_count = 0;
  // Particle mass of each material (kg), material_count values; optional (null: not written).
  const double* material_mass_kg = nullptr;
  std::size_t material_count = 0;
  // The rows this process writes in a shared file (io/shared_file.hpp): `count` rows of
  // particle_rows->total, `bond_count` rows of bond_rows->total, and bond_pairs then hold
  // rows of the whole file. Null: this process writes every row.
  const RowRuns* particle_rows = nullptr;
  const RowRuns* bond_rows = nullptr;

  std::size_t total_count() const { return particle_rows ? particle_rows->total : count; }
  std::size_t total_bond_count() const { return bond_rows ? bond_rows->total : bond_count; }
};

class SnapshotSeries {
 public:
  // dir: the snapshots folder (created if missing). Names are stored as HDF5
  // attributes so that a reader can decode body and material indices.
  SnapshotSeries(std::filesystem::path dir, std::vector<std::string> body_names,
                 std::vector<std::string> material_names);

  // Writes dir/snapshot_NNNNNN.h5 and rewrites dir/snapshots.xdmf, each to a
  // temporary name renamed into place. Throws std::invalid_argument if count > 0 and an array
  // is missing, std::runtime_error (naming the file) on I/O failure; the index and the
  // frame counter then stay as before the call. With a shared `sharing`, every process of
  // its group calls write() with its own rows (frame.particle_rows, frame.bond_rows) and
  // the committer renames the file and writes the index.
  void write(const SnapshotFrame& frame, const FileSharing& sharing = {});

  // Continues a series after a restart: the first `times_s.size()` frames (already in
  // dir, with these times and particle counts) stay in the index; the next write()
  // numbers its file after them, replacing any later file left by the interrupted run.
  void resume_after(const std::vector<double>& times_s, const std::vector<std::size_t>& counts);

  const std::filesystem::path& index_path() const { return index_path_; }
  std::size_t frames_written() const { return entries_.size(); }
  double frame_time_s(std::size_t k) const { return entries_[k].time_s; }
  std::size_t frame_count(std::size_t k) const { return entries_[k].count; }

 private:
  void write_index() const;

  struct Entry {
    std::string file_name;
    double time_s;
    std::size_t count;
  };
  std::filesystem::path dir_;
  std::filesystem::path index_path_;
  std::vector<std::string> body_names_;
  std::vector<std::string> material_names_;
  std::vector<Entry> entries_;
  std::vector<double> xyz_buffer_;          // count x 3 interleaving buffer, reused across writes
  std::vector<std::int64_t> vertex_index_;  // the row of each particle written, reused across writes
};

}  // namespace hvisim::io
