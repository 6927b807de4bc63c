// The state checksum's hash (state_checksum in simulation.hpp): FNV-1a over the bytes
// of each particle's position and velocity (m, m/s), particle after particle in id
// order. Fed one particle at a time, so that a distributed run can stream its
// particles to one rank in id order without gathering them all.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>

#include <fmt/format.h>

namespace hvisim {

class StateHash {
 public:
  void add(double x_m, double y_m, double z_m, double vx_m_per_s, double vy_m_per_s, double vz_m_per_s) {
    for (double v : {x_m, y_m, z_m, vx_m_per_s, vy_m_per_s, vz_m_per_s}) mix(v);
  }
  std::string hex() const { return fmt::format("{:016x}", h_); }

 private:
  void mix(double v) {
    unsigned char bytes[sizeof(double)];
    std::memcpy(bytes, &v, sizeof v);
    for (unsigned char c : bytes) {
      h_ ^= c;
      h_ *= 0x100000001b3ull;
    }
  }
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

}  // namespace hvisim
