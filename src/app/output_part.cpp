#include "app/output_part.hpp"

namespace hvisim {

DistributedOutput::DistributedOutput(const parallel::DistributedSimulation& sim)
    : comm_(sim.communicator()), particles_(comm_.sum(static_cast<std::uint64_t>(sim.owned_count()))) {
  if (parallel::SharedOutput::available() && sim.ids_are_rows())
    shared_ = std::make_unique<parallel::SharedOutput>(comm_);
}

OutputPart DistributedOutput::part(const parallel::DistributedSimulation& sim) {
  if (!shared_) {
    system_ = sim.gather();
    if (comm_.rank() != 0) return {};
    return {&system_.state, &system_.bonds, nullptr, nullptr, {}};
  }
  system_ = sim.owned_part();
  rows_ = io::RowRuns::of_rows(system_.state.id, particles_);
  const parallel::Communicator comm = comm_;
  return {&system_.state, &system_.bonds, &rows_, &shared_->sharing(), [comm](std::uint64_t local) {
            return io::RowRuns::block(comm.exclusive_sum(local), local, comm.sum(local));
          }};
}

}  // namespace hvisim
