// The threads' ranges of chunks: equal awake particles, equal measured cost, and the
// balance that carries the force pass's chunk times from one build to the next.
#include "dem/thread_ranges.hpp"
#include "dem/forces.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/verlet_drift.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace hvisim {
namespace {

// Runs the body with omp_get_max_threads() = threads, restoring it after.
template <class Body>
void with_threads(int threads, Body&& body) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  body();
  omp_set_num_threads(saved);
}

// Every chunk lies in exactly one range, in order.
void expect_ranges_cover_chunks(const ThreadRanges& r) {
  EXPECT_EQ(r.first_chunk(0), 0u);
  EXPECT_EQ(r.first_chunk(r.threads()), r.chunks());
  for (int t = 0; t < r.threads(); ++t) EXPECT_LE(r.first_chunk(t), r.first_chunk(t + 1)) << t;
}

TEST(ThreadRanges, EqualParticleCountsWithoutSkipOrCost) {
  with_threads(2, [] {
    const std::size_t n = 10 * kParticleChunk + 17;  // 11 chunks, the last one short
    const ThreadRanges r(n, nullptr);
    EXPECT_EQ(r.threads(), 2);
    EXPECT_EQ(r.chunks(), 11u);
    EXPECT_EQ(r.first_chunk(1), 5u);
    EXPECT_EQ(r.range_end(1), n);
    expect_ranges_cover_chunks(r);
  });
}

TEST(ThreadRanges, SkippedParticlesAreNotCounted) {
  with_threads(2, [] {
    const std::size_t n = 8 * kParticleChunk;
    std::vector<std::uint8_t> skip(n, 0);
    for (std::size_t i = 0; i < 4 * kParticleChunk; ++i) skip[i] = 1;  // the first half sleeps
    const ThreadRanges r(n, skip.data());
    EXPECT_EQ(r.first_chunk(1), 6u);  // 2 of the 4 awake chunks each
    expect_ranges_cover_chunks(r);
  });
}

TEST(ThreadRanges, EqualCostWhereChunksCostUnequally) {
  with_threads(2, [] {
    const std::size_t n = 12 * kParticleChunk;
    std::vector<double> cost(12, 1.0);
    cost[10] = cost[11] = 9.0;  // total 28: the first 10 chunks cost 10 (the first 11, 19)
    const ThreadRanges r(n, cost);
    EXPECT_EQ(r.first_chunk(1), 10u);  // 10 and 18, nearer to 14 each than 19 and 9
    expect_ranges_cover_chunks(r);
    const ThreadRanges uniform(n, std::vector<double>(12, 2.5));
    EXPECT_EQ(uniform.first_chunk(1), 6u);
    const ThreadRanges unmeasured(n, std::vector<double>(12, 0.0));  // no cost: equal counts
    EXPECT_EQ(unmeasured.first_chunk(1), 6u);
  });
  with_threads(3, [] {
    const ThreadRanges r(6 * kParticleChunk, std::vector<double>{5, 1, 1, 1, 1, 1});
    EXPECT_EQ(r.first_chunk(1), 1u);  // the first chunk alone is about a third: 5, 2, 3
    EXPECT_EQ(r.first_chunk(2), 3u);
    expect_ranges_cover_chunks(r);
  });
}

TEST(ThreadRanges, MoreThreadsThanChunksLeaveNoRangeOutOfOrder) {
  with_threads(8, [] {
    const ThreadRanges r(3 * kParticleChunk, std::vector<double>{0, 7, 0});
    EXPECT_EQ(r.threads(), 3);
    expect_ranges_cover_chunks(r);
  });
}

TEST(ThreadBalance, FollowsTheChunkTimesAddedSinceTheLastRebalance) {
  with_threads(2, [] {
    const std::size_t n = 8 * kParticleChunk;
    ThreadBalance b;
    b.rebalance(n, nullptr);  // nothing timed yet: equal counts
    EXPECT_EQ(b.ranges().first_chunk(1), 4u);
    for (std::size_t c = 0; c < 8; ++c) b.chunk_seconds()[c] = c < 2 ? 3.0 : 1.0;  // total 12
    b.rebalance(n, nullptr);
    EXPECT_EQ(b.ranges().first_chunk(1), 2u);  // chunks 0-1 cost 6 of 12
    // The times were cleared: without new ones the next split counts particles again.
    b.rebalance(n, nullptr);
    EXPECT_EQ(b.ranges().first_chunk(1), 4u);
    // Times forgotten, or of another particle count, are not used.
    for (std::size_t c = 0; c < 8; ++c) b.chunk_seconds()[c] = c < 2 ? 3.0 : 1.0;
    b.forget();
    b.rebalance(n, nullptr);
    EXPECT_EQ(b.ranges().first_chunk(1), 4u);
    for (std::size_t c = 0; c < 8; ++c) b.chunk_seconds()[c] = c < 2 ? 3.0 : 1.0;
    b.rebalance(16 * kParticleChunk, nullptr);
    EXPECT_EQ(b.ranges().chunks(), 16u);
    EXPECT_EQ(b.ranges().first_chunk(1), 8u);
    EXPECT_GT(b.bytes(), 0u);
  });
}

// Ranges made for another particle count are refused by every pass that takes them.
TEST(ThreadRanges, PassesRefuseRangesForAnotherParticleCount) {
  ParticleState s;
  s.resize(10);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.id[i] = i;
    s.x_m[i] = 1e-4 * static_cast<double>(i);
  }
  const ThreadRanges other(3 * kParticleChunk, nullptr);
  const std::vector<double> inverse_mass{1.0};
  EXPECT_THROW(open_kick_and_drift(s, inverse_mass, nullptr, 1e-9, Vec3{}, &other), std::invalid_argument);
  NeighborList list;
  EXPECT_THROW(NeighborListBuilder().build(s, 1.3e-4, list, nullptr, nullptr, &other), std::invalid_argument);
  ThreadBalance balance;
  balance.rebalance(3 * kParticleChunk, nullptr);
  InteractionTable table;
  table.material_count = 1;
  table.r0_m = 1e-4;
  table.sigma_m = 1e-4 / std::pow(2.0, 1.0 / 6.0);  // the LJ minimum at r0
  table.stiffness_N_per_m = {1.0};
  table.failure_length_m = {1.05e-4};
  table.mass_kg = {1.0};
  table.epsilon_J = {1e-9};
  BondSlots bonds;
  bonds.resize(s.size());
  NeighborListBuilder().build(s, 1.3e-4, list, &bonds);
  EXPECT_THROW(compute_forces(s, bonds, list, table, 0.0, nullptr, nullptr, SlotPath::fastest,
                              MeanStretch::computed, &balance),
               std::invalid_argument);
  // The right count passes.
  balance.rebalance(s.size(), nullptr);
  EXPECT_NO_THROW(compute_forces(s, bonds, list, table, 0.0, nullptr, nullptr, SlotPath::fastest,
                                 MeanStretch::computed, &balance));
  const ThreadRanges fitting(s.size(), nullptr);
  EXPECT_NO_THROW(open_kick_and_drift(s, inverse_mass, nullptr, 1e-9, Vec3{}, &fitting));
}

}  // namespace
}  // namespace hvisim
