// The ranks of a distributed run writing one HDF5 file together (io/shared_file.hpp):
// parallel HDF5 over MPI-IO, with collective dataset writes. Built when hvisim has MPI
// and the HDF5 library is the parallel one (Debian: libhdf5-openmpi-dev), which defines
// HVISIM_HAS_PARALLEL_HDF5; otherwise available() is false and a distributed run
// gathers the whole system on rank 0, which writes the same files alone.
#pragma once

#include "io/shared_file.hpp"
#include "parallel/communicator.hpp"

namespace hvisim::parallel {

class SharedOutput {
 public:
  // Whether this build can write shared files.
  static bool available();

  // Collective over `comm` (every rank of the run). Throws std::logic_error if !available().
  explicit SharedOutput(const Communicator& comm);
  ~SharedOutput();
  SharedOutput(const SharedOutput&) = delete;
  SharedOutput& operator=(const SharedOutput&) = delete;

  const io::FileSharing& sharing() const { return sharing_; }

 private:
  io::FileSharing sharing_;
};

}  // namespace hvisim::parallel
