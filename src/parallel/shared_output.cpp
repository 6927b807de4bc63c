#include "parallel/shared_output.hpp"

#include <hdf5.h>
#include <unistd.h>

#include <stdexcept>

#ifdef HVISIM_HAS_PARALLEL_HDF5
#include <mpi.h>
#endif

namespace hvisim::parallel {

bool SharedOutput::available() {
#ifdef HVISIM_HAS_PARALLEL_HDF5
  return true;
#else
  return false;
#endif
}

SharedOutput::SharedOutput(const Communicator& comm) {
#ifdef HVISIM_HAS_PARALLEL_HDF5
  sharing_.access = H5Pcreate(H5P_FILE_ACCESS);
  sharing_.transfer = H5Pcreate(H5P_DATASET_XFER);
  if (sharing_.access < 0 || sharing_.transfer < 0 ||
      H5Pset_fapl_mpio(sharing_.access, comm.size() > 1 ? MPI_COMM_WORLD : MPI_COMM_SELF, MPI_INFO_NULL) <
          0 ||
      H5Pset_dxpl_mpio(sharing_.transfer, H5FD_MPIO_COLLECTIVE) < 0)
    throw std::runtime_error("cannot set up parallel HDF5 (MPI-IO) for the output files");
  sharing_.commits = comm.rank() == 0;
  // The committer's pid names the temporary file that every rank opens.
  sharing_.committer_pid = comm.broadcast_value(static_cast<long>(::getpid()), 0);
  sharing_.wait_for_all = [comm] { (void)comm.max(0.0); };
#else
  (void)comm;
  throw std::logic_error("SharedOutput: this hvisim is built without parallel HDF5");
#endif
}

SharedOutput::~SharedOutput() {
  if (sharing_.access != H5P_DEFAULT) H5Pclose(sharing_.access);
  if (sharing_.transfer != H5P_DEFAULT) H5Pclose(sharing_.transfer);
}

}  // namespace hvisim::parallel
