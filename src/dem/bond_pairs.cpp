// intact_bond_pairs: flattens the per-particle bond slots into (i, j) pairs with i < j.
#include "dem/bond_pairs.hpp"

namespace hvisim {

void intact_bond_pairs(const BondSlots& bonds, std::vector<std::uint32_t>& pairs,
                       const std::uint64_t* row_of) {
  pairs.clear();
  for (std::size_t i = 0; i < bonds.particles(); ++i) {
    const std::uint32_t* slots = bonds.of(i);
    const std::uint64_t row = row_of ? row_of[i] : i;
    for (int s = 0; s < kMaxBondsPerParticle; ++s) {
      const std::uint32_t j = slots[s];
      if (bonds.intact(i, s) && j > row) {
        pairs.push_back(static_cast<std::uint32_t>(row));
        pairs.push_back(j);
      }
    }
  }
}

}  // namespace hvisim
