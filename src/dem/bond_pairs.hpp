// The intact bonds as a flat list of index pairs, for output (snapshots) and analysis.
#pragma once

#include <cstdint>
#include <vector>

#include "dem/bond_slots.hpp"

namespace hvisim {

// Overwrites `pairs` with (i, j), i < j, for every intact bond, in order of i
// and then of slot: 2 values per bond. Each bond is listed once although both particles hold it.
// `row_of` (optional) numbers the particles of a part of a system whose slots hold the
// partners' rows in the whole system (parallel::assemble_part): pairs are then rows.
void intact_bond_pairs(const BondSlots& bonds, std::vector<std::uint32_t>& pairs,
                       const std::uint64_t* row_of = nullptr);

inline std::vector<std::uint32_t> intact_bond_pairs(const BondSlots& bonds) {
  std::vector<std::uint32_t> pairs;
  intact_bond_pairs(bonds, pairs);
  return pairs;
}

}  // namespace hvisim
