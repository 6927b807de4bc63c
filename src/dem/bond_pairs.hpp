// The intact bonds as a flat list of index pairs, for output (snapshots) and analysis.
#pragma once

#include <cstdint>
#include <vector>

#include "dem/bond_slots.hpp"

namespace hvisim {

// Overwrites `pairs` with (i, j), i < j, for every intact bond, in order of i
// and then of slot: 2 values per bond. Each bond is listed once although both particles hold it.
void intact_bond_pairs(const BondSlots& bonds, std::vector<std::uint32_t>& pairs);

inline std::vector<std::uint32_t> intact_bond_pairs(const BondSlots& bonds) {
  std::vector<std::uint32_t> pairs;
  intact_bond_pairs(bonds, pairs);
  return pairs;
}

}  // namespace hvisim
