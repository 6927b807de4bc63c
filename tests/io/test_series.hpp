// Deterministic particle frames shared by the io tests and write_test_series; the same formulas
// are repeated in test_series.py, so keep each value a single IEEE operation chain as written.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "io/snapshot_writer.hpp"

namespace hvisim::io::testing {

inline const std::vector<std::string> kBodyNames{"projectile", "bumper", "rear wall"};
inline const std::vector<std::string> kMaterialNames{"Al 2017-T4", "Al 6061-T6"};
inline constexpr std::size_t kFrames = 3;
inline constexpr std::uint64_t kFirstId = 1ULL << 40;  // above 2^32: a 32-bit reader would lose it

inline std::size_t count_of_frame(std::size_t frame) { return frame + 1 < kFrames ? 5 : 3; }

// Owns the arrays of one test frame and hands out a SnapshotFrame view of them.
struct TestFrame {
  std::vector<std::uint64_t> id;
  std::vector<double> x_m, y_m, z_m, vx_m_per_s, vy_m_per_s, vz_m_per_s, x0_m, y0_m, z0_m;
  std::vector<std::int32_t> body, material, intact_bonds;
  double time_s = 0.0;
  std::int64_t step = 0;

  explicit TestFrame(std::size_t frame) {
    const double f = static_cast<double>(frame);
    time_s = f * 1.25e-7;
    step = static_cast<std::int64_t>(frame) * 100;
    for (std::size_t i = 0; i < count_of_frame(frame); ++i) {
      const double d = static_cast<double>(i);
      id.push_back(kFirstId + 977 * i);
      x_m.push_back(d * 0.1 + f * 0.001);
      y_m.push_back(d * 0.2 - f * 0.002);
      z_m.push_back(f * 1e-6 - d * 0.3);
      vx_m_per_s.push_back(3000.0 + d);
      vy_m_per_s.push_back(d * -1.5);
      vz_m_per_s.push_back(f * 7.25);
      x0_m.push_back(d * 0.1);
      y0_m.push_back(d * 0.2);
      z0_m.push_back(d * -0.3);
      body.push_back(static_cast<std::int32_t>(i % 3));
      material.push_back(static_cast<std::int32_t>(i % 2));
      intact_bonds.push_back(static_cast<std::int32_t>(12 - i - frame));
    }
  }

  SnapshotFrame view() const {
    return SnapshotFrame{time_s,
                         step,
                         id.size(),
                         id.data(),
                         x_m.data(),
                         y_m.data(),
                         z_m.data(),
                         vx_m_per_s.data(),
                         vy_m_per_s.data(),
                         vz_m_per_s.data(),
                         x0_m.data(),
                         y0_m.data(),
                         z0_m.data(),
                         body.data(),
                         material.data(),
                         intact_bonds.data()};
  }
};

}  // namespace hvisim::io::testing
