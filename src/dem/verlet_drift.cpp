#include "dem/verlet_drift.hpp"

#include "dem/thread_ranges.hpp"

#include <algorithm>
#include <limits>

namespace hvisim {

DriftSpeeds open_kick_and_drift(ParticleState& s, const std::vector<double>& inverse_mass_per_kg,
                                const std::uint8_t* skip, double dt_s, Vec3 reference_m_per_s,
                                const ThreadRanges* given_ranges) {
  const std::size_t n = s.size();
  const double half_dt = 0.5 * dt_s;
  const double wx = reference_m_per_s.x, wy = reference_m_per_s.y, wz = reference_m_per_s.z;
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  double max_dv2 = 0;
  double lo[3] = {kInfinity, kInfinity, kInfinity};
  double hi[3] = {-kInfinity, -kInfinity, -kInfinity};
  // Min and max are exact: the result is the same for any thread count.
  // The same ranges of chunks per thread as the force pass (thread_ranges.hpp).
  ThreadRanges own_ranges(0, nullptr);
  const ThreadRanges& ranges = pass_ranges(given_ranges, n, skip, own_ranges, "drift");
  // The arrays as local pointers: stores through them cannot then move the vectors'
  // own pointers, which the compiler would otherwise reload for every particle.
  double* __restrict x = s.x_m.data(), * __restrict y = s.y_m.data(), * __restrict z = s.z_m.data();
  double *__restrict vx_of = s.vx_m_per_s.data(), *__restrict vy_of = s.vy_m_per_s.data(),
                     *__restrict vz_of = s.vz_m_per_s.data();
  const double *fx = s.fx_N.data(), *fy = s.fy_N.data(), *fz = s.fz_N.data();
  const std::uint8_t* fixed = s.fixed.data();
  const std::int32_t* material = s.material.data();
  const double* inverse_mass = inverse_mass_per_kg.data();
  // The positions' cache lines are fetched for writing kWriteAhead particles ahead.
  // The force pass of the other threads has just read some of them (their particles'
  // partners across the range boundary, about 5 % of the lines on 2 threads), and a
  // store to a line that another core holds waits for that copy to be invalidated:
  // on 2 threads this pass took 1.6 times as long after a force pass as right after
  // itself. Asked for early, the invalidations overlap (docs/performance.md).
  constexpr std::size_t kWriteAhead = 64;
#pragma omp parallel num_threads(ranges.threads()) reduction(max : max_dv2, hi[:3]) reduction(min : lo[:3])
  for (int range = omp_get_thread_num(); range < ranges.threads(); range += omp_get_num_threads()) {
    const std::size_t end = ranges.range_end(range);
    for (std::size_t i = ranges.range_begin(range); i < end; ++i) {
      if (i % 8 == 0 && i + kWriteAhead < end) {  // once per line of 8 doubles
        __builtin_prefetch(x + i + kWriteAhead, 1);
        __builtin_prefetch(y + i + kWriteAhead, 1);
        __builtin_prefetch(z + i + kWriteAhead, 1);
      }
      if (skip && skip[i]) continue;
      double vx = 0, vy = 0, vz = 0;  // a fixed particle stays where it is
      if (!fixed[i]) {
        const double c = half_dt * inverse_mass[static_cast<std::size_t>(material[i])];
        vx = vx_of[i] + c * fx[i];
        vy = vy_of[i] + c * fy[i];
        vz = vz_of[i] + c * fz[i];
        vx_of[i] = vx;
        vy_of[i] = vy;
        vz_of[i] = vz;
        x[i] += dt_s * vx;
        y[i] += dt_s * vy;
        z[i] += dt_s * vz;
      }
      const double dx = vx - wx, dy = vy - wy, dz = vz - wz;
      max_dv2 = std::max(max_dv2, dx * dx + dy * dy + dz * dz);
      lo[0] = std::min(lo[0], vx);
      lo[1] = std::min(lo[1], vy);
      lo[2] = std::min(lo[2], vz);
      hi[0] = std::max(hi[0], vx);
      hi[1] = std::max(hi[1], vy);
      hi[2] = std::max(hi[2], vz);
    }
  }
  return {max_dv2, {lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}};
}

}  // namespace hvisim
