#include "parallel/communicator.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>

#ifdef HVISIM_HAS_MPI
#include <mpi.h>
#endif

namespace hvisim::parallel {

#ifdef HVISIM_HAS_MPI

namespace {

bool g_initialised_here = false;

void check(int code, const char* what) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  throw std::runtime_error(std::string(what) + ": " + std::string(text, static_cast<std::size_t>(length)));
}

int as_count(std::size_t bytes) {
  if (bytes > 0x7fffffffu) throw std::length_error("MPI message above 2 GiB from one rank to another");
  return static_cast<int>(bytes);
}

// One value reduced over all ranks.
template <class T>
T all_reduce(T value, MPI_Datatype type, MPI_Op op) {
  T out{};
  check(MPI_Allreduce(&value, &out, 1, type, op, MPI_COMM_WORLD), "MPI_Allreduce");
  return out;
}

}  // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
  if (active()) return;
  int provided = 0;
  check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  g_initialised_here = true;
  // Errors come back as codes (and then exceptions) instead of aborting inside MPI.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
}

MpiSession::~MpiSession() {
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (g_initialised_here && !finalised) MPI_Finalize();
}

bool MpiSession::active() {
  int initialised = 0, finalised = 0;
  MPI_Initialized(&initialised);
  MPI_Finalized(&finalised);
  return initialised && !finalised;
}

Communicator Communicator::world() {
  if (!MpiSession::active()) return self();
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return Communicator(true, rank, size);
}

double Communicator::max(double value) const {
  return world_ ? all_reduce(value, MPI_DOUBLE, MPI_MAX) : value;
}

double Communicator::min(double value) const {
  return world_ ? all_reduce(value, MPI_DOUBLE, MPI_MIN) : value;
}

std::uint64_t Communicator::exclusive_sum(std::uint64_t value) const {
  if (!world_) return 0;
  std::uint64_t out = 0;
  check(MPI_Exscan(&value, &out, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD), "MPI_Exscan");
  return rank_ == 0 ? 0 : out;  // MPI leaves rank 0's result undefined
}

std::uint64_t Communicator::sum(std::uint64_t value) const {
  return world_ ? all_reduce(value, MPI_UINT64_T, MPI_SUM) : value;
}

std::int64_t Communicator::sum(std::int64_t value) const {
  return world_ ? all_reduce(value, MPI_INT64_T, MPI_SUM) : value;
}

double Communicator::sum(double value) const {
  return world_ ? all_reduce(value, MPI_DOUBLE, MPI_SUM) : value;
}

bool Communicator::any(bool value) const {
  if (!world_) return value;
  int in = value ? 1 : 0, out = 0;
  check(MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD), "MPI_Allreduce");
  return out != 0;
}

void Communicator::max(std::vector<double>& values) const {
  if (!world_ || values.empty()) return;
  check(MPI_Allreduce(MPI_IN_PLACE, values.data(), as_count(values.size()), MPI_DOUBLE, MPI_MAX,
                      MPI_COMM_WORLD),
        "MPI_Allreduce");
}

void Communicator::min(std::vector<double>& values) const {
  if (!world_ || values.empty()) return;
  check(MPI_Allreduce(MPI_IN_PLACE, values.data(), as_count(values.size()), MPI_DOUBLE, MPI_MIN,
                      MPI_COMM_WORLD),
        "MPI_Allreduce");
}

void Communicator::max(std::vector<std::uint8_t>& values) const {
  if (!world_ || values.empty()) return;
  check(MPI_Allreduce(MPI_IN_PLACE, values.data(), as_count(values.size()), MPI_UINT8_T, MPI_MAX,
                      MPI_COMM_WORLD),
        "MPI_Allreduce");
}

void Communicator::sum(std::vector<std::uint64_t>& values) const {
  if (!world_ || values.empty()) return;
  check(MPI_Allreduce(MPI_IN_PLACE, values.data(), as_count(values.size()), MPI_UINT64_T, MPI_SUM,
                      MPI_COMM_WORLD),
        "MPI_Allreduce");
}

RankBuffers Communicator::exchange(RankBuffers to_rank) const {
  if (to_rank.size() != static_cast<std::size_t>(size_))
    throw std::invalid_argument("Communicator::exchange: one buffer per rank expected");
  if (!world_) return to_rank;
  const auto ranks = static_cast<std::size_t>(size_);
  std::vector<int> send_counts(ranks), recv_counts(ranks), send_offsets(ranks), recv_offsets(ranks);
  std::vector<std::byte> send;
  for (std::size_t r = 0; r < ranks; ++r) {
    send_counts[r] = as_count(to_rank[r].size());
    send_offsets[r] = as_count(send.size());
    send.insert(send.end(), to_rank[r].begin(), to_rank[r].end());
  }
  check(MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, MPI_COMM_WORLD),
        "MPI_Alltoall");
  std::size_t total = 0;
  for (std::size_t r = 0; r < ranks; ++r) {
    recv_offsets[r] = as_count(total);
    total += static_cast<std::size_t>(recv_counts[r]);
  }
  std::vector<std::byte> received(total);
  check(MPI_Alltoallv(send.data(), send_counts.data(), send_offsets.data(), MPI_BYTE, received.data(),
                      recv_counts.data(), recv_offsets.data(), MPI_BYTE, MPI_COMM_WORLD),
        "MPI_Alltoallv");
  RankBuffers from_rank(ranks);
  for (std::size_t r = 0; r < ranks; ++r) {
    const auto* first = received.data() + recv_offsets[r];
    from_rank[r].assign(first, first + recv_counts[r]);
  }
  return from_rank;
}

RankBuffers Communicator::exchange(RankBuffers to_rank, const std::vector<std::size_t>& expected) const {
  const auto ranks = static_cast<std::size_t>(size_);
  if (to_rank.size() != ranks || expected.size() != ranks)
    throw std::invalid_argument("Communicator::exchange: one buffer and one size per rank expected");
  if (!world_) return to_rank;
  constexpr int kTag = 17;
  RankBuffers from_rank(ranks);
  std::vector<MPI_Request> requests;
  requests.reserve(2 * ranks);
  for (std::size_t r = 0; r < ranks; ++r) {
    if (static_cast<int>(r) == rank_) {
      from_rank[r] = std::move(to_rank[r]);
      continue;
    }
    if (expected[r] == 0) continue;
    from_rank[r].resize(expected[r]);
    requests.emplace_back();
    check(MPI_Irecv(from_rank[r].data(), as_count(expected[r]), MPI_BYTE, static_cast<int>(r), kTag,
                    MPI_COMM_WORLD, &requests.back()),
          "MPI_Irecv");
  }
  for (std::size_t r = 0; r < ranks; ++r) {
    if (static_cast<int>(r) == rank_ || to_rank[r].empty()) continue;
    requests.emplace_back();
    check(MPI_Isend(to_rank[r].data(), as_count(to_rank[r].size()), MPI_BYTE, static_cast<int>(r), kTag,
                    MPI_COMM_WORLD, &requests.back()),
          "MPI_Isend");
  }
  check(MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
  return from_rank;
}

RankBuffers Communicator::gather(std::vector<std::byte> bytes, int root) const {
  if (!world_) return RankBuffers{std::move(bytes)};
  const int count = as_count(bytes.size());
  std::vector<int> counts(rank_ == root ? static_cast<std::size_t>(size_) : 0);
  check(MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, root, MPI_COMM_WORLD), "MPI_Gather");
  std::vector<int> offsets(counts.size());
  std::size_t total = 0;
  for (std::size_t r = 0; r < counts.size(); ++r) {
    offsets[r] = as_count(total);
    total += static_cast<std::size_t>(counts[r]);
  }
  std::vector<std::byte> all(total);
  check(MPI_Gatherv(bytes.data(), count, MPI_BYTE, all.data(), counts.data(), offsets.data(), MPI_BYTE, root,
                    MPI_COMM_WORLD),
        "MPI_Gatherv");
  RankBuffers from_rank(counts.size());
  for (std::size_t r = 0; r < counts.size(); ++r)
    from_rank[r].assign(all.data() + offsets[r], all.data() + offsets[r] + counts[r]);
  return from_rank;
}

std::vector<std::byte> Communicator::broadcast(std::vector<std::byte> bytes, int root) const {
  if (!world_) return bytes;
  std::uint64_t size = bytes.size();
  check(MPI_Bcast(&size, 1, MPI_UINT64_T, root, MPI_COMM_WORLD), "MPI_Bcast");
  bytes.resize(size);
  check(MPI_Bcast(bytes.data(), as_count(size), MPI_BYTE, root, MPI_COMM_WORLD), "MPI_Bcast");
  return bytes;
}

void Communicator::abort(int exit_code) const {
  if (world_) MPI_Abort(MPI_COMM_WORLD, exit_code);
  std::exit(exit_code);
}

#else  // a single process: every collective is the identity

void Communicator::abort(int exit_code) const { std::exit(exit_code); }

MpiSession::MpiSession(int&, char**&) {}
MpiSession::~MpiSession() = default;
bool MpiSession::active() { return false; }
Communicator Communicator::world() { return self(); }
double Communicator::max(double value) const { return value; }
double Communicator::min(double value) const { return value; }
std::uint64_t Communicator::sum(std::uint64_t value) const { return value; }
std::uint64_t Communicator::exclusive_sum(std::uint64_t) const { return 0; }
std::int64_t Communicator::sum(std::int64_t value) const { return value; }
double Communicator::sum(double value) const { return value; }
bool Communicator::any(bool value) const { return value; }
void Communicator::max(std::vector<double>&) const {}
void Communicator::min(std::vector<double>&) const {}
void Communicator::max(std::vector<std::uint8_t>&) const {}
void Communicator::sum(std::vector<std::uint64_t>&) const {}
RankBuffers Communicator::exchange(RankBuffers to_rank) const {
  if (to_rank.size() != 1)
    throw std::invalid_argument("Communicator::exchange: one buffer per rank expected");
  return to_rank;
}
RankBuffers Communicator::exchange(RankBuffers to_rank, const std::vector<std::size_t>&) const {
  return exchange(std::move(to_rank));
}
RankBuffers Communicator::gather(std::vector<std::byte> bytes, int) const {
  return RankBuffers{std::move(bytes)};
}
std::vector<std::byte> Communicator::broadcast(std::vector<std::byte> bytes, int) const { return bytes; }

#endif

Communicator Communicator::self() { return Communicator(false, 0, 1); }

bool MpiSession::launched_by_mpi() {
  // Open MPI, PMIx (Open MPI 4+, Slurm), PMI (MPICH, Intel MPI, Slurm).
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"})
    if (std::getenv(variable)) return true;
  return false;
}

}  // namespace hvisim::parallel
