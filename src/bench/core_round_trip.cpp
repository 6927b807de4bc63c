#include "bench/core_round_trip.hpp"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>

namespace hvisim {
namespace {

bool pin_this_thread(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

}  // namespace

std::optional<CoreRoundTrip> measure_core_round_trip(int exchanges) {
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (pthread_getaffinity_np(pthread_self(), sizeof allowed, &allowed) != 0) return std::nullopt;
  std::array<int, 2> cpus{-1, -1};
  int found = 0;
  for (int c = 0; c < CPU_SETSIZE && found < 2; ++c)
    if (CPU_ISSET(c, &allowed)) cpus[static_cast<std::size_t>(found++)] = c;
  if (found < 2) return std::nullopt;

  constexpr int kBatches = 5;
  const std::int64_t per_batch = std::max(1, exchanges / kBatches);
  // The counter, alone in its cache line: the leader makes it odd, the partner answers
  // with the next even value. Each round trip moves the line there and back.
  struct alignas(64) Token {
    std::atomic<std::int64_t> value{0};
  } token;
  std::atomic<int> ready{0}, pinned{0};
  std::array<double, kBatches> batch_ns{};

  std::thread partner([&] {
    pinned += pin_this_thread(cpus[1]) ? 1 : 0;
    ++ready;
    while (ready.load() < 2) {
    }
    if (pinned.load() < 2) return;
    const std::int64_t last = 2 * per_batch * kBatches;
    for (std::int64_t odd = 1; odd < last; odd += 2) {
      while (token.value.load(std::memory_order_acquire) != odd) {
      }
      token.value.store(odd + 1, std::memory_order_release);
    }
  });
  std::thread leader([&] {
    pinned += pin_this_thread(cpus[0]) ? 1 : 0;
    ++ready;
    while (ready.load() < 2) {
    }
    if (pinned.load() < 2) return;
    std::int64_t even = 0;
    for (double& ns : batch_ns) {
      const auto start = std::chrono::steady_clock::now();
      for (std::int64_t k = 0; k < per_batch; ++k, even += 2) {
        token.value.store(even + 1, std::memory_order_release);
        while (token.value.load(std::memory_order_acquire) != even + 2) {
        }
      }
      ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count() /
           static_cast<double>(per_batch);
    }
  });
  leader.join();
  partner.join();
  if (pinned.load() < 2) return std::nullopt;
  // The median: a batch in which the host took one of the vCPUs away for a while is left out.
  std::sort(batch_ns.begin(), batch_ns.end());
  return CoreRoundTrip{cpus[0], cpus[1], batch_ns[kBatches / 2]};
}

}  // namespace hvisim
