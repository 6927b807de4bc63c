// The few collective operations the distributed engine needs, over MPI when hvisim
// is built with it (HVISIM_HAS_MPI) and as a single process otherwise, so that the
// engine has one code path: on one rank every exchange is a copy.
//
// Every operation is collective: all ranks of the communicator call it in the same
// order. max and min of doubles are exact in any order; a sum of doubles is not
// (its last bits depend on how the terms are split among the ranks), so it serves
// diagnostics only (the energy audit), never the state.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

namespace hvisim::parallel {

// Initialises MPI for the lifetime of the object (MPI_Init_thread, funnelled: only the
// main thread calls MPI, OpenMP threads compute in between) and finalises it.
// Without MPI it does nothing. Create one, first thing in main().
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  // True if MPI runs (built with it and initialised here or before).
  static bool active();
  // True if this process was started by an MPI launcher (mpirun, mpiexec, srun):
  // only then does main() initialise MPI, so that a plain `hvisim run` never does.
  static bool launched_by_mpi();
};

// Bytes sent to or received from each rank, indexed by rank.
using RankBuffers = std::vector<std::vector<std::byte>>;

class Communicator {
 public:
  // All processes of the run (MPI_COMM_WORLD), or this process alone when MPI is not active.
  static Communicator world();
  // This process alone, whatever the build.
  static Communicator self();

  int rank() const { return rank_; }
  int size() const { return size_; }

  double max(double value) const;
  double min(double value) const;
  std::uint64_t sum(std::uint64_t value) const;
  // The sum of the values of the ranks before this one (0 on rank 0).
  std::uint64_t exclusive_sum(std::uint64_t value) const;
  std::int64_t sum(std::int64_t value) const;
  double sum(double value) const;  // for diagnostics (see above)
  bool any(bool value) const;
  // Element-wise over ranks, in place (every rank passes the same length).
  void max(std::vector<double>& values) const;
  void min(std::vector<double>& values) const;
  void max(std::vector<std::uint8_t>& values) const;
  void sum(std::vector<std::uint64_t>& values) const;

  // Sends to_rank[r] to rank r (to_rank.size() == size()) and returns what each rank
  // sent to this one (MPI_Alltoallv); the buffer to this rank itself is moved across.
  RankBuffers exchange(RankBuffers to_rank) const;

  // The same when each rank already knows how many bytes it gets from each other rank
  // (expected[r]): point-to-point messages between the ranks that have something to
  // send, no collective (the ghost refresh of every step).
  RankBuffers exchange(RankBuffers to_rank, const std::vector<std::size_t>& expected) const;

  // Every rank's bytes on rank `root`, in rank order (other ranks get an empty list).
  RankBuffers gather(std::vector<std::byte> bytes, int root) const;

  // Rank `root`'s bytes on every rank.
  std::vector<std::byte> broadcast(std::vector<std::byte> bytes, int root) const;
  // Rank `root`'s value (trivially copyable) on every rank.
  template <class T>
  T broadcast_value(T value, int root) const {
    static_assert(std::is_trivially_copyable_v<T>);
    std::vector<std::byte> bytes(sizeof value);
    std::memcpy(bytes.data(), &value, sizeof value);
    bytes = broadcast(std::move(bytes), root);
    std::memcpy(&value, bytes.data(), sizeof value);
    return value;
  }

  // Ends every rank with `exit_code` (MPI_Abort), for an error on one rank that the
  // others cannot know of: they would otherwise wait in the next collective for ever.
  // Not collective. On a single process: std::exit.
  [[noreturn]] void abort(int exit_code) const;

 private:
  Communicator(bool world, int rank, int size) : world_(world), rank_(rank), size_(size) {}
  bool world_;  // MPI_COMM_WORLD; false: this process alone
  int rank_;
  int size_;
};

}  // namespace hvisim::parallel
