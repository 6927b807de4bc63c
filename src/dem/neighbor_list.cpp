#include "dem/neighbor_list.hpp"

#include "dem/thread_ranges.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <experimental/simd>
#include <stdexcept>
#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace hvisim {
namespace {

namespace stdx = std::experimental;

using Clock = std::chrono::steady_clock;

using Lanes = stdx::fixed_size_simd<double, 4>;

// Bit l set where lane l of r2 is below limit (one compare and one movemask with AVX).
unsigned lanes_below(const Lanes& r2, double limit) {
#if defined(__AVX__)
  alignas(32) double a[4];
  r2.copy_to(a, stdx::vector_aligned);
  return static_cast<unsigned>(
      _mm256_movemask_pd(_mm256_cmp_pd(_mm256_load_pd(a), _mm256_set1_pd(limit), _CMP_LT_OQ)));
#else
  unsigned bits = 0;
  for (int l = 0; l < 4; ++l) bits |= static_cast<unsigned>(r2[l] < limit) << l;
  return bits;
#endif
}

bool is_slot_partner(const BondSlots* slots, std::size_t i, std::uint32_t j) {
  if (!slots) return false;
  const std::uint32_t* p = slots->of(i);
  for (int b = 0; b < kMaxBondsPerParticle; ++b)
    if (p[b] == j) return true;
  return false;
}

}  // namespace

void NeighborListBuilder::prepare_grid(const ParticleState& s, double radius_m) {
  const std::size_t n = s.size();
  // The force loop gathers with signed 32-bit indices (forces.cpp).
  if (n >= 0x7fffffffull) throw std::length_error("more than 2^31 - 1 particles in one process");
  cell_m_ = radius_m;
  inv_cell_ = 1.0 / radius_m;

  // About one bucket per two particles (a cell of the list radius holds about three
  // in a solid): collisions only add candidates. At least 4, so that the three
  // buckets of a row's cells are distinct (gather_candidates).
  std::uint64_t buckets = 4;
  bucket_shift_ = 62;
  while (2 * buckets < n) {
    buckets <<= 1;
    --bucket_shift_;
  }
  bucket_mask_ = buckets - 1;

  cell_key_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    cell_key_[i] = pack(cell_of(s.x_m[i]), cell_of(s.y_m[i]), cell_of(s.z_m[i]));

  // Counting sort by bucket, stable (by index within a bucket): count into the
  // bucket ends, then place from the back.
  bucket_start_.assign(buckets + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++bucket_start_[bucket(cell_key_[i]) + 1];
  for (std::uint64_t b = 0; b < buckets; ++b) bucket_start_[b + 1] += bucket_start_[b];
  sorted_.resize(n);
  for (std::size_t i = n; i-- > 0;) {
    const std::uint32_t b = bucket(cell_key_[i]);
    // bucket_start_[b + 1] serves as the moving end of bucket b and ends at the start of b + 1.
    sorted_[--bucket_start_[b + 1]] = static_cast<std::uint32_t>(i);
  }
  // Each end moved down to its bucket's start; shift back so that [start[b], start[b+1]) is bucket b.
  for (std::uint64_t b = 0; b < buckets; ++b) bucket_start_[b] = bucket_start_[b + 1];
  bucket_start_[buckets] = static_cast<std::uint32_t>(n);
}

void NeighborListBuilder::build(const ParticleState& s, double radius_m, NeighborList& list,
                                const BondSlots* slot_partners, const std::uint8_t* skip,
                                const ThreadRanges* given_ranges, NeighborBuildScratch sorted) {
  const std::size_t n = s.size();
  prepare_grid(s, radius_m);
  if (!sorted.x) {
    for (auto* v : {&own_scratch_x_, &own_scratch_y_, &own_scratch_z_}) v->resize(n);
    sorted = {own_scratch_x_.data(), own_scratch_y_.data(), own_scratch_z_.data()};
  }
  // The positions in bucket order, so that a gather reads each row's buckets as one run.
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t j = sorted_[k];
    sorted.x[k] = s.x_m[j];
    sorted.y[k] = s.y_m[j];
    sorted.z[k] = s.z_m[j];
  }
  list.radius_m = radius_m;
  ++list.builds;

  // One pass: each chunk of particles collects its lists into its own buffer,
  // then the buffers are concatenated in chunk order.
  // The threads' ranges of chunks: the given ones, or ranges balanced by this pass's own
  // time per chunk at the last build (thread_ranges.hpp), which it times again.
  ThreadRanges own_ranges(0, nullptr);
  if (!given_ranges) balance_.rebalance(n, skip);
  const ThreadRanges& ranges =
      given_ranges ? pass_ranges(given_ranges, n, skip, own_ranges, "neighbour build") : balance_.ranges();
  double* chunk_seconds = given_ranges ? nullptr : balance_.chunk_seconds();
  const std::size_t chunks = ranges.chunks();
  if (chunk_lists_.size() < chunks) chunk_lists_.resize(chunks);
  list.offset.resize(n + 1);
  list.offset[0] = 0;
  // A chunk's time runs from the end of the thread's chunk before (the start of the
  // pass for its first).
  Clock::time_point last_end = Clock::now();
#pragma omp parallel num_threads(ranges.threads()) firstprivate(last_end)
  {
    Candidates near;  // of the last cell seen: particles in storage order share cells in runs
    for (int range = omp_get_thread_num(); range < ranges.threads(); range += omp_get_num_threads())
      for (std::size_t chunk = ranges.first_chunk(range); chunk < ranges.first_chunk(range + 1); ++chunk) {
        std::vector<std::uint32_t>& out = chunk_lists_[chunk];
        out.clear();
        near.valid = false;
        const std::size_t end = ranges.chunk_end(chunk);
        for (std::size_t i = ranges.chunk_begin(chunk); i < end; ++i) {
          const std::size_t first = out.size();
          if (skip && skip[i]) {
            list.offset[i + 1] = 0;
            continue;
          }
          if (!near.valid || near.cell != cell_key_[i]) gather_candidates(s, i, sorted, near);
          append_within(s, i, near, slot_partners, out);
          std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
          list.offset[i + 1] = static_cast<std::uint32_t>(out.size() - first);
        }
        if (chunk_seconds) {
          const Clock::time_point now = Clock::now();
          chunk_seconds[chunk] += std::chrono::duration<double>(now - last_end).count();
          last_end = now;
        }
      }
  }
  // Where each chunk's lists start in the whole list, in chunk order.
  chunk_list_start_.resize(chunks + 1);
  std::uint64_t total = 0;
  for (std::size_t chunk = 0; chunk < chunks; ++chunk) {
    chunk_list_start_[chunk] = static_cast<std::uint32_t>(total);
    total += chunk_lists_[chunk].size();
    if (total >= 0xffffffffull) throw std::length_error("neighbour list longer than 2^32 entries");
  }
  chunk_list_start_[chunks] = static_cast<std::uint32_t>(total);
  list.index.resize(total);
  // Each thread turns the counts of its own chunks into offsets and copies their lists,
  // on the ranges of the pass above, so that a line of offsets stays with the core that
  // wrote it (one thread summing over all particles took 6 to 7 ms per 1000 steps of
  // the benchmark scene on 2 threads, this 4 to 5).
#pragma omp parallel num_threads(ranges.threads())
  for (int range = omp_get_thread_num(); range < ranges.threads(); range += omp_get_num_threads())
    for (std::size_t chunk = ranges.first_chunk(range); chunk < ranges.first_chunk(range + 1); ++chunk) {
      std::uint32_t offset = chunk_list_start_[chunk];
      const std::size_t end = ranges.chunk_end(chunk);
      for (std::size_t i = ranges.chunk_begin(chunk); i < end; ++i) {
        offset += list.offset[i + 1];
        list.offset[i + 1] = offset;
      }
      std::copy(chunk_lists_[chunk].begin(), chunk_lists_[chunk].end(),
                list.index.begin() + chunk_list_start_[chunk]);
    }
}

void NeighborListBuilder::gather_candidates(const ParticleState& s, std::size_t i,
                                            const NeighborBuildScratch& sorted, Candidates& near) const {
  // The cell from the position, as prepare_grid found it (pack() wraps it into the key).
  const std::int64_t cx = cell_of(s.x_m[i]), cy = cell_of(s.y_m[i]), cz = cell_of(s.z_m[i]);
  near.cell = cell_key_[i];
  near.valid = true;
  std::size_t c = 0;
  // Appends the particles of buckets [b, e) that lie in row `row` at cx - 1 .. cx + 1
  // (`first` is the key of cx - 1; cells wrap at 2^21 as keys do). Inlined: GCC 12 kept it
  // a call, 9 to 27 per cell, which cost the build 6 % (BM_NeighborBuild).
  // Candidates are written whole vectors at a time: room for one more beyond the count.
  constexpr std::size_t kSlack = 8;
  const std::uint32_t* order = sorted_.data();
  const double *sx = sorted.x, *sy = sorted.y, *sz = sorted.z;
  const auto append = [&](std::uint32_t b, std::uint32_t e, std::uint64_t first, std::int64_t dy,
                          std::int64_t dz) __attribute__((always_inline)) {
    const std::uint32_t begin = bucket_start_[b], end = bucket_start_[e];
    if (near.index.size() < c + (end - begin) + kSlack) near.resize(2 * (c + (end - begin) + kSlack));
    // The count in a local, not through the captured reference, so that it stays in a register.
    std::size_t n = c;
    std::uint32_t* index = near.index.data();
    double *x = near.x.data(), *y = near.y.data(), *z = near.z.data();
#if defined(__AVX512F__) && defined(__AVX512VL__)
    // Eight at a time: the lanes whose cell (from the position, as cell_of computes it)
    // is one of the three asked for, compressed to the front and stored. Hash collisions
    // put other cells in these buckets; far cells that share a key (cells wrap at 2^21)
    // are left out here too, and they are out of reach anyway, so the list is the same.
    (void)first;
    const __m512d inv = _mm512_set1_pd(inv_cell_);
    const __m512d row_y = _mm512_set1_pd(static_cast<double>(cy + dy)),
                  row_z = _mm512_set1_pd(static_cast<double>(cz + dz));
    const __m512d lowest_x = _mm512_set1_pd(static_cast<double>(cx - 1)),
                  highest_x = _mm512_set1_pd(static_cast<double>(cx + 1));
    constexpr int kFloor = _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC;
    for (std::uint32_t k = begin; k < end; k += 8) {
      const __mmask8 live = end - k >= 8 ? __mmask8{0xff} : static_cast<__mmask8>((1u << (end - k)) - 1);
      const __m512d px = _mm512_maskz_loadu_pd(live, sx + k), py = _mm512_maskz_loadu_pd(live, sy + k),
                    pz = _mm512_maskz_loadu_pd(live, sz + k);
      const __m512d cell_x = _mm512_maskz_roundscale_pd(live, _mm512_mul_pd(px, inv), kFloor);
      const __m512d cell_y = _mm512_maskz_roundscale_pd(live, _mm512_mul_pd(py, inv), kFloor);
      const __m512d cell_z = _mm512_maskz_roundscale_pd(live, _mm512_mul_pd(pz, inv), kFloor);
      // Four independent compares, then their and: a shorter chain than masked compares.
      const __mmask8 keep = live & _mm512_cmp_pd_mask(cell_y, row_y, _CMP_EQ_OQ) &
                            _mm512_cmp_pd_mask(cell_z, row_z, _CMP_EQ_OQ) &
                            _mm512_cmp_pd_mask(cell_x, lowest_x, _CMP_GE_OQ) &
                            _mm512_cmp_pd_mask(cell_x, highest_x, _CMP_LE_OQ);
      _mm512_storeu_pd(x + n, _mm512_maskz_compress_pd(keep, px));
      _mm512_storeu_pd(y + n, _mm512_maskz_compress_pd(keep, py));
      _mm512_storeu_pd(z + n, _mm512_maskz_compress_pd(keep, pz));
      const __m256i j = _mm256_maskz_loadu_epi32(live, order + k);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(index + n), _mm256_maskz_compress_epi32(keep, j));
      n += static_cast<std::size_t>(std::popcount(static_cast<unsigned>(keep)));
    }
#else
    const std::uint64_t row = first >> kCellBits;
    for (std::uint32_t k = begin; k < end; ++k) {  // branch-free append
      const std::uint32_t j = order[k];
      index[n] = j;
      x[n] = sx[k];
      y[n] = sy[k];
      z[n] = sz[k];
      // Hash collisions put other cells in these buckets: keep only the three cells asked for.
      const std::uint64_t key = cell_key_[j];
      n += static_cast<std::size_t>(((key >> kCellBits) == row) & (((key - first) & kCellMask) <= 2));
    }
#endif
    c = n;
  };
  for (std::int64_t dz = -1; dz <= 1; ++dz)
    for (std::int64_t dy = -1; dy <= 1; ++dy) {
      const std::uint64_t first = pack(cx - 1, cy + dy, cz + dz);
      const std::uint32_t b = bucket(first);
      // The three cells' buckets are consecutive unless the table or cx wraps between
      // them; they are distinct either way (at least 4 buckets).
      const std::uint32_t b1 = bucket(pack(cx, cy + dy, cz + dz)),
                          b2 = bucket(pack(cx + 1, cy + dy, cz + dz));
      if (b1 == b + 1 && b2 == b + 2) {
        append(b, b + 3, first, dy, dz);
      } else {
        append(b, b + 1, first, dy, dz);
        append(b1, b1 + 1, first, dy, dz);
        append(b2, b2 + 1, first, dy, dz);
      }
    }
  near.count = c;
}

void NeighborListBuilder::append_within(const ParticleState& s, std::size_t i, Candidates& near,
                                        const BondSlots* slot_partners,
                                        std::vector<std::uint32_t>& out) const {
  const double xi = s.x_m[i], yi = s.y_m[i], zi = s.z_m[i];
  const double r2max = cell_m_ * cell_m_;
  // Distances four candidates at a time, into one bit per candidate (GCC 12 leaves
  // the plain loop scalar), then the candidates within reach (except i) picked out
  // by their bits: about 12 of the 80 or so candidates in a solid.
  // The bits of 64 candidates are gathered in a register and stored once.
  const std::size_t count = near.count;
  const std::size_t words = (count + 63) / 64;
  if (near.within_bits.size() < words) near.within_bits.resize(words);
  std::uint64_t word = 0;
  std::size_t k = 0;
  for (; k + 4 <= count; k += 4) {
    const Lanes dx = xi - Lanes(near.x.data() + k, stdx::element_aligned);
    const Lanes dy = yi - Lanes(near.y.data() + k, stdx::element_aligned);
    const Lanes dz = zi - Lanes(near.z.data() + k, stdx::element_aligned);
    word |= static_cast<std::uint64_t>(lanes_below(dx * dx + dy * dy + dz * dz, r2max)) << (k % 64);
    if ((k + 4) % 64 == 0) {
      near.within_bits[k / 64] = word;
      word = 0;
    }
  }
  for (; k < count; ++k) {
    const double dx = xi - near.x[k], dy = yi - near.y[k], dz = zi - near.z[k];
    if (dx * dx + dy * dy + dz * dz < r2max) word |= std::uint64_t{1} << (k % 64);
  }
  if (count % 64 != 0) near.within_bits[count / 64] = word;
  std::size_t c = 0;
  const auto self = static_cast<std::uint32_t>(i);
  for (std::size_t w = 0; w < words; ++w)
    for (std::uint64_t bits = near.within_bits[w]; bits != 0; bits &= bits - 1) {
      const std::uint32_t j = near.index[64 * w + static_cast<std::size_t>(std::countr_zero(bits))];
      near.kept[c] = j;
      c += static_cast<std::size_t>(j != self);
    }
  if (!slot_partners) {
    out.insert(out.end(), near.kept.begin(), near.kept.begin() + static_cast<std::ptrdiff_t>(c));
    return;
  }
  // Leave out the bond-slot partners: one vector compare of j against the 12 slots
  // (the 4 spare lanes hold i, never a candidate).
  using Slots = stdx::fixed_size_simd<std::uint32_t, 16>;
  const std::uint32_t* p = slot_partners->of(i);
  const Slots partners([&](auto b) { return b < kMaxBondsPerParticle ? p[b] : self; });
  for (std::size_t kept = 0; kept < c; ++kept) {
    const std::uint32_t j = near.kept[kept];
    if (stdx::none_of(partners == j)) out.push_back(j);
  }
}

std::size_t NeighborListBuilder::bytes() const {
  std::size_t lists = chunk_lists_.capacity() * sizeof(std::vector<std::uint32_t>);
  for (const auto& l : chunk_lists_) lists += l.capacity() * sizeof(std::uint32_t);
  const std::size_t own_scratch =
      (own_scratch_x_.capacity() + own_scratch_y_.capacity() + own_scratch_z_.capacity()) * sizeof(double);
  return lists + own_scratch + balance_.bytes() + cell_key_.capacity() * sizeof(std::uint64_t) +
         (bucket_start_.capacity() + sorted_.capacity() + chunk_list_start_.capacity()) *
             sizeof(std::uint32_t);
}

NeighborList brute_force_neighbor_list(const ParticleState& s, double radius_m,
                                       const BondSlots* slot_partners) {
  const std::size_t n = s.size();
  NeighborList list;
  list.radius_m = radius_m;
  list.offset.assign(n + 1, 0);
  const double r2max = radius_m * radius_m;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i || is_slot_partner(slot_partners, i, static_cast<std::uint32_t>(j))) continue;
      const double dx = s.x_m[i] - s.x_m[j], dy = s.y_m[i] - s.y_m[j], dz = s.z_m[i] - s.z_m[j];
      if (dx * dx + dy * dy + dz * dz < r2max) list.index.push_back(static_cast<std::uint32_t>(j));
    }
    list.offset[i + 1] = static_cast<std::uint32_t>(list.index.size());
  }
  return list;
}

}  // namespace hvisim
