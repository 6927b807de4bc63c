#include "bench/core_round_trip.hpp"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <system_error>
#include <thread>

namespace hvisim {
namespace {

using Clock = std::chrono::steady_clock;

bool pin_this_thread(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

// The whole measurement stops after this long: where other threads keep one of the two
// CPUs busy (a loaded machine, OMP_WAIT_POLICY=active), the hand-overs wait whenever
// the CPU is theirs.
constexpr std::chrono::milliseconds kBudget{250};
constexpr std::int64_t kStop = -1;  // the leader's "no more hand-overs" to the partner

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
  std::array<double, kBatches> batch_ns;
  batch_ns.fill(std::numeric_limits<double>::infinity());  // batches not timed sort last
  int batches_timed = 0;

  const auto start_together = [&](int cpu) {
    pinned += pin_this_thread(cpu) ? 1 : 0;
    ++ready;
    while (ready.load() < 2) {
    }
    return pinned.load() == 2;
  };
  const auto answer = [&] {
    if (!start_together(cpus[1])) return;
    for (std::int64_t odd = 1;; odd += 2) {
      std::int64_t seen;
      while ((seen = token.value.load(std::memory_order_acquire)) != odd)
        if (seen == kStop) return;
      token.value.store(odd + 1, std::memory_order_release);
    }
  };
  // The leader is a thread of its own too: pinning the caller (OpenMP's initial thread)
  // would change the affinity it keeps and hands to the threads it starts later.
  const auto lead = [&] {
    if (!start_together(cpus[0])) return;
    const Clock::time_point began = Clock::now();
    std::int64_t even = 0;
    bool over_budget = false;
    for (int batch = 0; batch < kBatches && !over_budget; ++batch) {
      const Clock::time_point start = Clock::now();
      std::int64_t done = 0;
      for (; done < per_batch; ++done, even += 2) {
        token.value.store(even + 1, std::memory_order_release);
        while (token.value.load(std::memory_order_acquire) != even + 2) {
        }
        if (done % 64 == 63 && Clock::now() - began > kBudget) {
          over_budget = true;
          ++done;
          break;
        }
      }
      batch_ns[static_cast<std::size_t>(batches_timed++)] =
          std::chrono::duration<double, std::nano>(Clock::now() - start).count() / static_cast<double>(done);
    }
    token.value.store(kStop, std::memory_order_release);
  };
  std::thread partner;
  try {
    partner = std::thread(answer);
  } catch (const std::system_error&) {  // no thread to be had: nothing measured
    return std::nullopt;
  }
  try {
    std::thread leader(lead);
    leader.join();
  } catch (const std::system_error&) {  // no second thread: let the partner go
    pinned = 0;
    ready = 2;
  }
  partner.join();
  if (batches_timed == 0) return std::nullopt;
  // The median: a batch in which the host took one of the vCPUs away for a while is left out.
  std::sort(batch_ns.begin(), batch_ns.end());
  return CoreRoundTrip{cpus[0], cpus[1], batch_ns[static_cast<std::size_t>(batches_timed / 2)]};
}

}  // namespace hvisim
