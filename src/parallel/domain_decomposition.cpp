#include "parallel/domain_decomposition.hpp"

#include "geometry/axis_box.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace hvisim::parallel {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

const std::vector<double>& coordinate(const ParticleState& s, int axis) {
  return axis == 0 ? s.x_m : axis == 1 ? s.y_m : s.z_m;
}

// Splits the particles members[first, last) among ranks [rank, rank + ranks) inside `box`.
void bisect(const ParticleState& s, std::vector<std::uint32_t>& members, std::size_t first, std::size_t last,
            DomainBox box, int rank, int ranks, std::vector<DomainBox>& out) {
  if (ranks == 1) {
    out[static_cast<std::size_t>(rank)] = box;
    return;
  }
  const int left_ranks = ranks / 2;
  // The longest extent of these particles (the first axis on a tie).
  int axis = 0;
  double longest = -1;
  for (int a = 0; a < 3; ++a) {
    const auto& c = coordinate(s, a);
    double lo = kInfinity, hi = -kInfinity;
    for (std::size_t k = first; k < last; ++k) {
      lo = std::min(lo, c[members[k]]);
      hi = std::max(hi, c[members[k]]);
    }
    if (hi - lo > longest) {
      longest = hi - lo;
      axis = a;
    }
  }
  const auto& c = coordinate(s, axis);
  const std::size_t count = last - first;
  const std::size_t split =
      first + count * static_cast<std::size_t>(left_ranks) / static_cast<std::size_t>(ranks);
  double cut = 0;
  if (count == 0) {  // no particles: halve the box where it is finite, else cut at 0
    const double lo = box.lo[axis], hi = box.hi[axis];
    cut = (lo > -kInfinity && hi < kInfinity) ? 0.5 * (lo + hi)
                                              : (lo > -kInfinity ? lo : (hi < kInfinity ? hi : 0.0));
  } else {
    const auto by_coordinate = [&](std::uint32_t a, std::uint32_t b) {
      return c[a] < c[b] || (c[a] == c[b] && s.id[a] < s.id[b]);
    };
    const auto begin = members.begin() + static_cast<std::ptrdiff_t>(first);
    std::nth_element(begin, members.begin() + static_cast<std::ptrdiff_t>(split),
                     members.begin() + static_cast<std::ptrdiff_t>(last), by_coordinate);
    // Particles on the lattice plane through the split share its coordinate: cut
    // below that plane or just above it, whichever leaves the closer count.
    const double plane = split < last ? c[members[split]] : c[members[last - 1]];
    std::size_t below = 0, on = 0;
    double above = kInfinity;  // the next coordinate above the plane
    for (std::size_t k = first; k < last; ++k) {
      const double v = c[members[k]];
      below += v < plane;
      on += v == plane;
      if (v > plane) above = std::min(above, v);
    }
    const std::size_t target = split - first;
    const auto gap = [](std::size_t a, std::size_t b) { return a > b ? a - b : b - a; };
    cut = (above < kInfinity && gap(below + on, target) < gap(below, target)) ? above : plane;
  }
  // A half-open box: particles at x < cut go left; the rest (x >= cut) right.
  const auto middle = std::partition(members.begin() + static_cast<std::ptrdiff_t>(first),
                                     members.begin() + static_cast<std::ptrdiff_t>(last),
                                     [&](std::uint32_t i) { return c[i] < cut; });
  const auto mid = static_cast<std::size_t>(middle - members.begin());
  DomainBox left = box, right = box;
  left.hi[axis] = cut;
  right.lo[axis] = cut;
  bisect(s, members, first, mid, left, rank, left_ranks, out);
  bisect(s, members, mid, last, right, rank + left_ranks, ranks - left_ranks, out);
}

}  // namespace

double DomainBox::distance_squared(double x, double y, double z) const {
  return box_distance_squared(lo, hi, x, y, z);
}

std::vector<DomainBox> bisect_domains(const ParticleState& s, int ranks) {
  if (ranks < 1) throw std::invalid_argument(fmt::format("bisect_domains: {} ranks; at least 1", ranks));
  std::vector<std::uint32_t> members(s.size());
  std::iota(members.begin(), members.end(), 0u);
  std::vector<DomainBox> boxes(static_cast<std::size_t>(ranks));
  const DomainBox everything{{-kInfinity, -kInfinity, -kInfinity}, {kInfinity, kInfinity, kInfinity}};
  bisect(s, members, 0, members.size(), everything, 0, ranks, boxes);
  return boxes;
}

std::vector<int> ranks_within(const std::vector<DomainBox>& boxes, int rank, double distance_m) {
  const DomainBox& mine = boxes.at(static_cast<std::size_t>(rank));
  std::vector<int> near;
  for (std::size_t r = 0; r < boxes.size(); ++r) {
    if (static_cast<int>(r) == rank) continue;
    double gap2 = 0;  // the boxes' gap along each axis (0 where they overlap); faces may be infinite
    for (int a = 0; a < 3; ++a) {
      const double gap = std::max({boxes[r].lo[a] - mine.hi[a], mine.lo[a] - boxes[r].hi[a], 0.0});
      gap2 += gap * gap;
    }
    if (gap2 < distance_m * distance_m) near.push_back(static_cast<int>(r));
  }
  return near;
}

int owner_of(const std::vector<DomainBox>& boxes, double x, double y, double z) {
  for (std::size_t r = 0; r < boxes.size(); ++r)
    if (boxes[r].contains(x, y, z)) return static_cast<int>(r);
  throw std::runtime_error(fmt::format("no domain holds the point ({}, {}, {}) m", x, y, z));
}

}  // namespace hvisim::parallel
