// Bonds stored per particle: each particle owns kMaxBondsPerParticle slots that
// hold the storage index of a bonded partner, or kNoBond. A bond i-j appears in
// both particles' slots, so each particle computes its own bond forces without
// writing to its partner (no atomics, any thread count gives the same bits).
// Slots are ordered by the partner's id. A slot is cleared when its bond breaks;
// bonds are never created after t = 0.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hvisim {

inline constexpr int kMaxBondsPerParticle = 12;  // nearest neighbours in FCC and HCP
inline constexpr std::uint32_t kNoBond = 0xffffffffu;

struct BondSlots {
  std::vector<std::uint32_t> partner;  // size = particles * kMaxBondsPerParticle

  void resize(std::size_t particles) { partner.assign(particles * kMaxBondsPerParticle, kNoBond); }
  std::uint32_t* of(std::size_t i) { return partner.data() + i * kMaxBondsPerParticle; }
  const std::uint32_t* of(std::size_t i) const { return partner.data() + i * kMaxBondsPerParticle; }

  int intact_count(std::size_t i) const {
    int n = 0;
    for (int s = 0; s < kMaxBondsPerParticle; ++s) n += of(i)[s] != kNoBond;
    return n;
  }
};

}  // namespace hvisim
