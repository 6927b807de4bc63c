// Sums over particles whose result does not depend on the thread count:
// fixed blocks are summed in parallel, then the block sums in order.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace hvisim {

template <class Term>
double deterministic_sum(std::size_t n, Term term) {
  constexpr std::size_t kBlock = 4096;
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<double> partial(blocks, 0.0);
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < blocks; ++b) {
    double sum = 0.0;
    const std::size_t end = std::min(n, (b + 1) * kBlock);
    for (std::size_t i = b * kBlock; i < end; ++i) sum += term(i);
    partial[b] = sum;
  }
  double total = 0.0;
  for (double p : partial) total += p;
  return total;
}

}  // namespace hvisim
