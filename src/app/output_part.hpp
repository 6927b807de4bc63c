// What one process writes of a run's particle files (snapshots and checkpoints), and
// how a rank of a distributed run finds its share.
//
// Output in a distributed run [ours]: with parallel HDF5 (parallel/shared_output.hpp)
// every rank writes its own particles into each file, at the rows given by their ids,
// so the files are a single process's (but for the order of the snapshot's bond rows)
// and a checkpoint resumes on any number of ranks. Without it, rank 0 writes the files
// alone from the whole system gathered in id order.
#pragma once

#include "dem/bond_slots.hpp"
#include "dem/particle_state.hpp"
#include "io/shared_file.hpp"
#include "parallel/distributed_simulation.hpp"
#include "parallel/shared_output.hpp"

#include <cstdint>
#include <functional>
#include <memory>

namespace hvisim {

struct OutputPart {
  const ParticleState* state = nullptr;      // null: this process writes nothing
  const BondSlots* bonds = nullptr;          // with rows: the partners are rows (ids) of the whole system
  const io::RowRuns* rows = nullptr;         // the particles' rows in the files; null: all rows
  const io::FileSharing* sharing = nullptr;  // the group writing each file together; null: alone
  // With rows, collective: this process's block of the bond rows of a snapshot in which
  // it writes `local` bonds.
  std::function<io::RowRuns(std::uint64_t local)> bond_rows;
};

// One rank's share of the particle files of a distributed run.
class DistributedOutput {
 public:
  // Collective.
  explicit DistributedOutput(const parallel::DistributedSimulation& sim);
  // Collective. The rank's own particles (shared files) or, without parallel HDF5, the
  // whole system on rank 0 and nothing elsewhere; valid until the next call.
  OutputPart part(const parallel::DistributedSimulation& sim);
  bool shared() const { return shared_ != nullptr; }

 private:
  parallel::Communicator comm_;
  std::uint64_t particles_;
  std::unique_ptr<parallel::SharedOutput> shared_;  // null: rank 0 writes the gathered system
  parallel::AssembledSystem system_;                // the owned part, or the gathered whole
  io::RowRuns rows_;
};

}  // namespace hvisim
