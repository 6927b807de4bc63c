#include "app/run_engine.hpp"

#include "parallel/distributed_simulation.hpp"

#include <algorithm>
#include <cstring>
#include <utility>

namespace hvisim {
namespace {

// What both engines answer alike: Simulation and DistributedSimulation share these names.
template <class Engine>
class ForwardingEngine : public RunEngine {
 public:
  template <class... Args>
  explicit ForwardingEngine(Args&&... args) : sim_(std::forward<Args>(args)...) {}

  void step(bool measure) override { sim_.step(measure); }
  EnergyAudit audit() const override { return sim_.audit(); }
  std::vector<int> let_untouched_bodies_sleep() override { return sim_.let_untouched_bodies_sleep(); }
  const std::vector<int>& sleeping_bodies() const override { return sim_.sleeping_bodies(); }
  std::int64_t steps_done() const override { return sim_.steps_done(); }
  double time_s() const override { return sim_.time_s(); }
  double dt_s() const override { return sim_.dt_s(); }
  std::uint64_t broken_slots() const override { return sim_.broken_slots(); }
  const InteractionTable& table() const override { return sim_.table(); }

 protected:
  Engine sim_;
};

class SingleProcessEngine final : public ForwardingEngine<Simulation> {
 public:
  SingleProcessEngine(ParticleState state, BondSlots bonds, const InteractionTable& table, double dt_s,
                      double skin_fraction, std::int64_t steps_done, std::uint64_t broken_slots)
      : ForwardingEngine(std::move(state), std::move(bonds), table, dt_s, skin_fraction, steps_done,
                         broken_slots) {}

  bool writes() const override { return true; }
  int ranks() const override { return 1; }
  std::size_t particles() const override { return sim_.state().size(); }
  WholeSystem whole() override { return {&sim_.state(), &sim_.bonds()}; }
  OutputPart output_part() override { return {&sim_.state(), &sim_.bonds(), nullptr, nullptr, {}}; }
  std::string state_checksum() override { return hvisim::state_checksum(sim_.state()); }
  std::optional<std::string> find_instability(const EnergyAudit& audit, double initial_energy_J,
                                              double max_energy_drift,
                                              const std::vector<std::string>& body_names) override {
    return hvisim::find_instability(sim_, audit, initial_energy_J, max_energy_drift, body_names);
  }
  double agree_max(double value) const override { return value; }
  double imbalance() const override { return 1.0; }
  std::size_t rebalances() const override { return 0; }
  double imbalance_seen() const override { return 1.0; }
  void abort_others(int) const override {}
};

class DistributedEngine final : public ForwardingEngine<parallel::DistributedSimulation> {
 public:
  DistributedEngine(const parallel::Communicator& comm, const ParticleState& state, const BondSlots& bonds,
                    const InteractionTable& table, double dt_s, double skin_fraction, std::int64_t steps_done,
                    std::uint64_t broken_slots)
      : ForwardingEngine(comm, state, bonds, table, dt_s, skin_fraction, steps_done, broken_slots),
        comm_(comm),
        particles_(state.size()),
        output_(sim_) {}

  bool writes() const override { return comm_.rank() == 0; }
  int ranks() const override { return comm_.size(); }
  std::size_t particles() const override { return particles_; }

  WholeSystem whole() override {
    gathered_ = sim_.gather();
    if (!writes()) return {};
    return {&gathered_.state, &gathered_.bonds};
  }

  OutputPart output_part() override { return output_.part(sim_); }
  std::string state_checksum() override { return sim_.state_checksum(); }

  std::optional<std::string> find_instability(const EnergyAudit& audit, double initial_energy_J,
                                              double max_energy_drift,
                                              const std::vector<std::string>& body_names) override {
    // The cheap check on every rank; the state is gathered only to describe a problem.
    const bool non_finite = sim_.any_non_finite();
    if (!audit_looks_unstable(audit, non_finite, particles_, sim_.table().r0_m, initial_energy_J,
                              max_energy_drift))
      return std::nullopt;
    const auto [closest_id, closest_m] = sim_.closest_pair();
    const WholeSystem w = whole();
    std::vector<std::byte> message;
    if (w.state) {
      const auto at = std::lower_bound(w.state->id.begin(), w.state->id.end(), closest_id);
      const auto closest = static_cast<std::size_t>(at - w.state->id.begin());
      const std::optional<std::string> problem = hvisim::find_instability(
          GuardedState{*w.state, sim_.steps_done(), sim_.time_s(), sim_.table().r0_m, closest, closest_m},
          audit, initial_energy_J, max_energy_drift, body_names);
      const std::string text = problem.value_or("");
      message.resize(text.size());
      std::memcpy(message.data(), text.data(), text.size());
    }
    message = comm_.broadcast(std::move(message), 0);
    if (message.empty()) return std::nullopt;
    return std::string(reinterpret_cast<const char*>(message.data()), message.size());
  }

  double agree_max(double value) const override { return comm_.max(value); }
  double imbalance() const override { return sim_.imbalance(); }
  std::size_t rebalances() const override { return sim_.rebalances(); }
  double imbalance_seen() const override { return sim_.imbalance_seen(); }
  void abort_others(int exit_code) const override { comm_.abort(exit_code); }

 private:
  parallel::Communicator comm_;
  std::size_t particles_;
  parallel::AssembledSystem gathered_;
  DistributedOutput output_;
};

}  // namespace

std::unique_ptr<RunEngine> make_run_engine(const parallel::Communicator& comm, ParticleState state,
                                           BondSlots bonds, const InteractionTable& table, double dt_s,
                                           double skin_fraction, std::int64_t steps_done,
                                           std::uint64_t broken_slots) {
  if (comm.size() == 1)
    return std::make_unique<SingleProcessEngine>(std::move(state), std::move(bonds), table, dt_s,
                                                 skin_fraction, steps_done, broken_slots);
  return std::make_unique<DistributedEngine>(comm, state, bonds, table, dt_s, skin_fraction, steps_done,
                                             broken_slots);
}

}  // namespace hvisim
