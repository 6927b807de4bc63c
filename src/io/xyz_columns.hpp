// Conversion between three coordinate columns (structure of arrays, as the engine
// keeps them) and one N x 3 row-major array (as HDF5 files and ParaView store them).
#pragma once

#include <cstddef>
#include <vector>

namespace hvisim::io {

inline void interleave_xyz(const std::vector<double>& x, const std::vector<double>& y,
                           const std::vector<double>& z, std::vector<double>& xyz) {
  xyz.resize(3 * x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    xyz[3 * i] = x[i];
    xyz[3 * i + 1] = y[i];
    xyz[3 * i + 2] = z[i];
  }
}

inline void split_xyz(const std::vector<double>& xyz, std::vector<double>& x, std::vector<double>& y,
                      std::vector<double>& z) {
  const std::size_t n = xyz.size() / 3;
  x.resize(n);
  y.resize(n);
  z.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = xyz[3 * i];
    y[i] = xyz[3 * i + 1];
    z[i] = xyz[3 * i + 2];
  }
}

}  // namespace hvisim::io
