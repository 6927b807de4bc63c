// From particle ids to storage indices on one rank: an open-addressing hash table
// (linear probing, at most half full), so that mapping every bond partner's id at
// a redistribution costs O(1) per slot instead of a binary search.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hvisim::parallel {

class IdIndex {
 public:
  static constexpr std::uint32_t kAbsent = 0xffffffffu;

  // Indexes ids[k] -> k. The ids must be distinct.
  void build(const std::vector<std::uint64_t>& ids) {
    std::size_t capacity = 16;
    while (capacity < 2 * ids.size()) capacity <<= 1;
    mask_ = capacity - 1;
    keys_.assign(capacity, kEmpty);
    values_.resize(capacity);
    for (std::size_t k = 0; k < ids.size(); ++k) {
      std::size_t h = slot_of(ids[k]);
      while (keys_[h] != kEmpty) h = (h + 1) & mask_;
      keys_[h] = ids[k];
      values_[h] = static_cast<std::uint32_t>(k);
    }
  }

  // The index of `id`, or kAbsent.
  std::uint32_t find(std::uint64_t id) const {
    for (std::size_t h = slot_of(id);; h = (h + 1) & mask_) {
      if (keys_[h] == id) return values_[h];
      if (keys_[h] == kEmpty) return kAbsent;
    }
  }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};  // never an id (kNoPartnerId)
  std::size_t slot_of(std::uint64_t id) const {
    return static_cast<std::size_t>((id * 0x9E3779B97F4A7C15ull) >> 32) & mask_;
  }
  std::size_t mask_ = 0;
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> values_;
};

}  // namespace hvisim::parallel
