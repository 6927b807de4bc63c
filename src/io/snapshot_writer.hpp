// Snapshot time series: one HDF5 file per snapshot plus an XDMF index that
// ParaView (Xdmf3 reader) and h5py open directly.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace hvisim::io {

// A read-only view of the particle state at one instant (structure of arrays,
// all arrays of length `count`, in the engine's storage order). SI units.
struct SnapshotFrame {
  double time_s = 0.0;
  std::int64_t step = 0;
  std::size_t count = 0;
  const std::uint64_t* id = nullptr;          // stable particle id
  const double* x_m = nullptr;                // current position
  const double* y_m = nullptr;
  const double* z_m = nullptr;
  const double* vx_m_per_s = nullptr;
  const double* vy_m_per_s = nullptr;
  const double* vz_m_per_s = nullptr;
  const double* x0_m = nullptr;               // original (t = 0) position
  const double* y0_m = nullptr;
  const double* z0_m = nullptr;
  const std::int32_t* body = nullptr;         // 0 = projectile, 1.. = plates in flight order
  const std::int32_t* material = nullptr;     // index into the series' material names
  const std::int32_t* intact_bonds = nullptr; // bonds still intact on this particle
};

class SnapshotSeries {
 public:
  // dir: the snapshots folder (created if missing). Names are stored as HDF5
  // attributes so that a reader can decode body and material indices.
  SnapshotSeries(std::filesystem::path dir, std::vector<std::string> body_names,
                 std::vector<std::string> material_names);

  // Writes dir/snapshot_NNNNNN.h5 and rewrites dir/snapshots.xdmf, each to a
  // temporary name renamed into place. Throws std::runtime_error on I/O failure.
  void write(const SnapshotFrame& frame);

  const std::filesystem::path& index_path() const { return index_path_; }
  std::size_t frames_written() const { return entries_.size(); }

 private:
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
};

}  // namespace hvisim::io
