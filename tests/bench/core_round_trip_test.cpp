// The core-to-core round trip that `hvisim bench` notes: measured between two distinct
// CPUs where the process may use two, nothing on one, and the caller's affinity kept.
#include "bench/core_round_trip.hpp"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>
#include <atomic>
#include <cmath>
#include <thread>

namespace hvisim {
namespace {

int allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (pthread_getaffinity_np(pthread_self(), sizeof set, &set) != 0) return 0;
  return CPU_COUNT(&set);
}

TEST(CoreRoundTrip, IsMeasuredBetweenTwoCpusAndLeavesTheCallersAffinity) {
  if (allowed_cpus() < 2) GTEST_SKIP() << "this process may run on one CPU only";
  cpu_set_t before, after;
  CPU_ZERO(&before);
  CPU_ZERO(&after);
  ASSERT_EQ(pthread_getaffinity_np(pthread_self(), sizeof before, &before), 0);
  const std::optional<CoreRoundTrip> r = measure_core_round_trip(2000);
  ASSERT_EQ(pthread_getaffinity_np(pthread_self(), sizeof after, &after), 0);
  EXPECT_TRUE(CPU_EQUAL(&before, &after));
  ASSERT_TRUE(r.has_value());
  EXPECT_NE(r->cpu_a, r->cpu_b);
  EXPECT_TRUE(CPU_ISSET(r->cpu_a, &before));
  EXPECT_TRUE(CPU_ISSET(r->cpu_b, &before));
  // A round trip moves a cache line twice: more than nothing, and finite. (No bound
  // on its speed: this is a measurement of the machine, not a test of it.)
  EXPECT_GT(r->round_trip_ns, 0.0);
  EXPECT_TRUE(std::isfinite(r->round_trip_ns));
}

// A thread spinning on the partner's CPU (as OpenMP workers do with
// OMP_WAIT_POLICY=active) takes that CPU from the partner for whole time slices: the
// measurement still ends (at the latest at its time budget) and reports what it timed.
TEST(CoreRoundTrip, EndsWhileAnotherThreadSpinsOnTheSecondCpu) {
  if (allowed_cpus() < 2) GTEST_SKIP() << "this process may run on one CPU only";
  const std::optional<CoreRoundTrip> quiet = measure_core_round_trip(2000);
  ASSERT_TRUE(quiet.has_value());
  std::atomic<bool> stop{false};
  std::thread spinner([&] {
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(quiet->cpu_b, &one);
    pthread_setaffinity_np(pthread_self(), sizeof one, &one);
    while (!stop.load()) {
    }
  });
  const std::optional<CoreRoundTrip> r = measure_core_round_trip(50000);
  stop = true;
  spinner.join();
  ASSERT_TRUE(r.has_value());
  EXPECT_GT(r->round_trip_ns, 0.0);
  EXPECT_TRUE(std::isfinite(r->round_trip_ns));
}

TEST(CoreRoundTrip, IsNothingForAThreadThatMayRunOnOneCpuOnly) {
  std::optional<CoreRoundTrip> r{CoreRoundTrip{}};
  std::thread alone([&] {
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(sched_getcpu(), &one);
    ASSERT_EQ(pthread_setaffinity_np(pthread_self(), sizeof one, &one), 0);
    r = measure_core_round_trip(2000);
  });
  alone.join();
  EXPECT_FALSE(r.has_value());
}

}  // namespace
}  // namespace hvisim
