// Writing one HDF5 file from many processes at once (the ranks of a distributed run,
// through parallel HDF5 and MPI-IO), and from one process the same way.
//
// Every process of the group opens the file, creates the same datasets and attributes
// with the same values (HDF5 requires it: metadata calls are collective), and writes
// its own rows of each particle dataset. A particle's row is its id, so the file holds
// the particles in id order whichever process owned them: the same file a single
// process writes. One process, the committer, renames the finished file into place.
//
// parallel/shared_output.hpp makes a FileSharing for a communicator; a single process
// uses the default one (no sharing: its writes cover every row).
#pragma once

#include <hdf5.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string_view>
#include <vector>

namespace hvisim::io {

struct FileSharing {
  hid_t access = H5P_DEFAULT;          // file access property list (the MPI-IO driver)
  hid_t transfer = H5P_DEFAULT;        // dataset transfer property list (collective writes)
  bool commits = true;                 // this process renames the file into place and writes indices
  long committer_pid = 0;              // the committer's process id: the shared temporary name
  std::function<void()> wait_for_all;  // a barrier of the group; empty on a single process

  bool shared() const { return static_cast<bool>(wait_for_all); }
  // The temporary name every process of the group writes for `final_path`.
  std::filesystem::path temporary_for(const std::filesystem::path& final_path) const;
  void barrier() const {
    if (wait_for_all) wait_for_all();
  }
};

// The rows of a dataset of `total` rows that this process writes: runs of consecutive
// rows, ascending. Its data arrive packed, run after run.
struct RowRuns {
  std::uint64_t total = 0;
  std::vector<std::array<std::uint64_t, 2>> runs;  // {first row, row count}

  std::uint64_t count() const;
  static RowRuns all(std::uint64_t total) { return block(0, total, total); }
  static RowRuns none(std::uint64_t total) { return {total, {}}; }
  static RowRuns block(std::uint64_t first, std::uint64_t count, std::uint64_t total);
  // `rows` ascending and below `total` (throws std::invalid_argument otherwise).
  static RowRuns of_rows(const std::vector<std::uint64_t>& rows, std::uint64_t total);
};

// Creates dataset `name` of rows.total x columns elements (columns 0: 1-D) in `file`,
// writes this process's rows from `data` (rows.count() x columns, packed) with the
// transfer list `transfer`, and returns the open dataset (the caller adds attributes).
// Returns a negative id on an HDF5 failure; the caller reports it.
hid_t create_and_write_rows(hid_t file, const char* name, hid_t file_type, hid_t memory_type,
                            const RowRuns& rows, std::size_t columns, const void* data, hid_t transfer);

}  // namespace hvisim::io
