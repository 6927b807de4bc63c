// Recursive coordinate bisection of particles spread over the ranks [ours]: each rank
// passes only the positions it owns, and every rank gets the boxes that bisect_domains
// (domain_decomposition.hpp) cuts from all the positions together, bit for bit. No rank
// holds more than its own particles: each cut's extent, count and lattice plane come
// from reductions, all the cuts of one level of the tree together.
//
// The plane of a cut is the smallest coordinate p with #(v <= p) > target (the
// target-th coordinate in sorted order, as bisect_domains finds it by nth_element).
// It is found by a search that keeps low (#(v <= low) <= target) and high
// (#(v <= high) > target): each round reduces the next coordinate above low,
// cand = min{v > low}, and the counts at cand and at mid = (low + high) / 2. If
// #(v <= cand) > target, p = cand; otherwise low moves up to cand or mid, and high
// down to mid where that count passes the target. Each round halves (low, high] or
// ends the search: on a lattice we expect about log2(extent / plane spacing) rounds
// (an estimate, not measured), two reductions each, of one value per cut.
#pragma once

#include "parallel/communicator.hpp"
#include "parallel/domain_decomposition.hpp"

#include <vector>

namespace hvisim::parallel {

// Collective. `x`, `y`, `z`: the positions this rank owns (m); the union over the
// ranks is the set to cut into `domains` boxes (index = the rank that gets it).
std::vector<DomainBox> bisect_domains_distributed(const Communicator& comm, const std::vector<double>& x,
                                                  const std::vector<double>& y, const std::vector<double>& z,
                                                  int domains);

}  // namespace hvisim::parallel
