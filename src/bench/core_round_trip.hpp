// How long a cache line takes to go from one CPU to another and back: two threads,
// pinned to two CPUs, hand a counter to each other. The benchmark notes it before and
// after its steps. On a virtual machine it tells where the host put the vCPUs, which
// sets what a thread pays each time it reads or overwrites a line that another
// thread wrote or read last (docs/performance.md, "Where the host puts the two vCPUs").
#pragma once

#include <optional>

namespace hvisim {

struct CoreRoundTrip {
  int cpu_a = -1, cpu_b = -1;  // the CPUs the two threads were pinned to
  double round_trip_ns = 0;    // one hand-over there and back, the median of the batches
};

// Measured between the first two CPUs this thread may run on, `exchanges` round trips
// in five batches; nothing where it may run on only one CPU or a thread cannot be
// started or pinned. Takes about exchanges x 0.1 to 0.5 microseconds, and stops after
// 0.25 s whatever it has done then (the median of the batches timed, the last one
// cut short). The calling thread keeps its own affinity.
std::optional<CoreRoundTrip> measure_core_round_trip(int exchanges = 50000);

}  // namespace hvisim
