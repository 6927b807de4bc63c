// How the per-particle passes of a step (the drift, the force pass, the neighbour
// list build) share the particles among threads.
//
// Each thread takes one contiguous range of whole chunks of kParticleChunk
// particles, and the same range in the drift and the force pass, so that its
// particles stay in its own cache from one pass to the next (the list build, every
// ten to twenty steps, balances its own ranges, which differ by a few chunks). A
// pass that split the particles otherwise (a dynamic schedule, or chunks dealt
// round-robin, whose neighbours the hardware prefetcher pulls across) fetches much
// of its data from the other core's cache:
// on a two-vCPU virtual machine the drift then ran slower on 2 threads than on 1
// (docs/performance.md, "Threads that keep their particles").
//
// The ranges hold about the same number of particles that the passes do not skip
// (sleeping bodies, a rank's ghosts), so a body that sleeps in one block of the
// storage order does not leave a thread idle; or, where a pass's time per chunk has
// been measured (ThreadBalance), about the same time of that pass. Which
// thread computes a particle never changes its result: each particle's sums are its
// own, in a fixed order.
#pragma once

#include <omp.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace hvisim {

inline constexpr std::size_t kParticleChunk = 256;

class ThreadRanges {
 public:
  static constexpr int kMaxThreads = 256;

  // Ranges for n particles, those flagged in `skip` (may be null) not counted, one per
  // thread of omp_get_max_threads() (at most kMaxThreads).
  ThreadRanges(std::size_t n, const std::uint8_t* skip) : n_(n) {
    const std::size_t T = start(n);
    if (!skip) {
      split_evenly(T);
      return;
    }
    std::size_t awake = 0;
    for (std::size_t i = 0; i < n; ++i) awake += skip[i] == 0;
    // Range t starts at the first chunk whose preceding particles hold t / T of the awake ones.
    std::size_t seen = 0, t = 1;
    for (std::size_t c = 0; c < chunks_ && t < T; ++c) {
      while (t < T && seen * T >= awake * t) first_[t++] = c;
      const std::size_t end = std::min(n, (c + 1) * kParticleChunk);
      for (std::size_t i = c * kParticleChunk; i < end; ++i) seen += skip[i] == 0;
    }
    for (; t < T; ++t) first_[t] = chunks_;
  }

  // Ranges of about equal cost for n particles: chunk c costs chunk_cost[c] (>= 0, any
  // unit; size chunks_for(n)). Range t starts at the chunk boundary where the cost of
  // the chunks before it comes nearest to t / T of the total. With no cost at all,
  // equal particle counts.
  ThreadRanges(std::size_t n, const std::vector<double>& chunk_cost) : n_(n) {
    const std::size_t T = start(n);
    double total = 0;
    for (std::size_t c = 0; c < chunks_; ++c) total += chunk_cost[c];
    if (!(total > 0)) {
      split_evenly(T);
      return;
    }
    double before = 0;  // the cost of chunks [0, c)
    std::size_t t = 1;
    for (std::size_t c = 0; c < chunks_ && t < T; ++c) {
      const double through = before + chunk_cost[c];  // the cost of chunks [0, c]
      // Share t / T of the total lies within chunk c: start range t at c or c + 1.
      while (t < T && through * static_cast<double>(T) >= total * static_cast<double>(t)) {
        const double share = total * static_cast<double>(t) / static_cast<double>(T);
        first_[t++] = through - share < share - before ? c + 1 : c;
      }
      before = through;
    }
    for (; t < T; ++t) first_[t] = chunks_;
  }

  static std::size_t chunks_for(std::size_t n) { return (n + kParticleChunk - 1) / kParticleChunk; }

  int threads() const { return threads_; }
  std::size_t particles() const { return n_; }
  std::size_t chunks() const { return chunks_; }
  // Particles [begin, end) of chunk c.
  std::size_t chunk_begin(std::size_t c) const { return c * kParticleChunk; }
  std::size_t chunk_end(std::size_t c) const { return std::min(n_, (c + 1) * kParticleChunk); }

  // Range r holds chunks [first_chunk(r), first_chunk(r + 1)). Inside
  // `#pragma omp parallel num_threads(threads())`, thread t takes the ranges
  // t, t + team, ... (only range t when the team is as large as asked for):
  //   for (int r = omp_get_thread_num(); r < ranges.threads(); r += omp_get_num_threads())
  //     for (std::size_t c = ranges.first_chunk(r); c < ranges.first_chunk(r + 1); ++c) ...
  // (a plain loop rather than a callback, so that the loop's sums stay in registers).
  std::size_t first_chunk(int r) const { return first_[static_cast<std::size_t>(r)]; }
  // The particles of range r, [range_begin(r), range_end(r)).
  std::size_t range_begin(int r) const { return std::min(n_, first_chunk(r) * kParticleChunk); }
  std::size_t range_end(int r) const { return std::min(n_, first_chunk(r + 1) * kParticleChunk); }

 private:
  // Sets the chunks and threads for n particles and the ends of the first and last
  // range; returns the thread count T.
  std::size_t start(std::size_t n) {
    chunks_ = chunks_for(n);
    threads_ = static_cast<int>(
        std::clamp<std::size_t>(static_cast<std::size_t>(omp_get_max_threads()), 1,
                                std::max<std::size_t>(1, std::min<std::size_t>(chunks_, kMaxThreads))));
    const auto T = static_cast<std::size_t>(threads_);
    first_[0] = 0;
    first_[T] = chunks_;
    return T;
  }
  // The same number of chunks in each of the T ranges, to a chunk.
  void split_evenly(std::size_t T) {
    for (std::size_t t = 1; t < T; ++t) first_[t] = chunks_ * t / T;
  }

  std::size_t n_ = 0, chunks_ = 0;
  int threads_ = 1;
  std::array<std::size_t, kMaxThreads + 1> first_{};
};

// The ranges a pass takes: `given` when there are any, which must be for n particles
// (std::invalid_argument otherwise, naming the pass: another state's ranges would leave
// particles out or run past its arrays); else ranges of equal awake particles, made
// in `own`.
inline const ThreadRanges& pass_ranges(const ThreadRanges* given, std::size_t n, const std::uint8_t* skip,
                                       ThreadRanges& own, const char* pass) {
  if (!given) {
    own = ThreadRanges(n, skip);
    return own;
  }
  if (given->particles() != n)
    throw std::invalid_argument(std::string(pass) + ": thread ranges for " +
                                std::to_string(given->particles()) + " particles given for " +
                                std::to_string(n));
  return *given;
}

// Ranges that follow the work [ours]. Particles cost the force pass unequally: a
// particle with a broken or empty bond slot takes the slower slot loop, and one with
// list contacts adds a contact loop, so equal particle counts leave the thread with the
// impact zone behind (the benchmark scene on 2 threads: the threads waited for each
// other in about 10 % of the pass's time over 1000 steps, 20 % near the end; 2 % with
// these ranges, docs/performance.md). The force pass adds each chunk's time to chunk_seconds();
// rebalance() splits the chunks by that time, and the drift and the force pass use the
// result (the same ranges in both, as above). The list build keeps a ThreadBalance of
// its own, timed by its own chunks: its cost per particle follows the candidates, not
// the bonds and contacts (on 2 threads the ranges of the force pass left one thread
// 5 to 10 % longer in the build). The times only move work between threads: the
// results are the same bits.
class ThreadBalance {
 public:
  const ThreadRanges& ranges() const { return ranges_; }
  // Where the force pass adds each chunk's seconds (size ranges().chunks()).
  double* chunk_seconds() { return chunk_seconds_.data(); }

  // New ranges for n particles from the chunk times added since the last call, which
  // it then clears; by awake particles (skip as in ThreadRanges) when none were added,
  // or when the particle count changed.
  void rebalance(std::size_t n, const std::uint8_t* skip) {
    const std::size_t chunks = ThreadRanges::chunks_for(n);
    double total = 0;
    for (double t : chunk_seconds_) total += t;
    if (chunk_seconds_.size() == chunks && total > 0)
      ranges_ = ThreadRanges(n, chunk_seconds_);
    else
      ranges_ = ThreadRanges(n, skip);
    chunk_seconds_.assign(chunks, 0.0);
  }
  // Drops the times added so far (they describe a split of the work that has changed,
  // e.g. before a sleeping body woke), so that the next rebalance counts awake particles.
  void forget() { std::fill(chunk_seconds_.begin(), chunk_seconds_.end(), 0.0); }
  std::size_t bytes() const { return chunk_seconds_.capacity() * sizeof(double); }

 private:
  ThreadRanges ranges_{0, nullptr};
  std::vector<double> chunk_seconds_;
};

}  // namespace hvisim
