#include "parallel/distributed_bisection.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace hvisim::parallel {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::size_t ulen(int n) { return static_cast<std::size_t>(n); }

// A box of the tree and the ranks [rank, rank + ranks) that share it.
struct Node {
  DomainBox box;
  int rank;
  int ranks;
};

// What the search knows of one cut of the current level.
struct Cut {
  int axis = 0;
  std::uint64_t count = 0;
  std::uint64_t target = 0;  // the particles the left side should get
  double low = 0, high = 0;  // #(v <= low) <= target < #(v <= high)
  double plane = 0;          // p, once found
  bool found = false;
  double at = 0;  // where the cut goes
};

// One level of the tree: the nodes still shared by several ranks are cut together.
class Level {
 public:
  Level(const Communicator& comm, const std::vector<double>* const (&xyz)[3], const std::vector<Node>& nodes,
        const std::vector<std::uint32_t>& node_of)
      : comm_(comm), xyz_(xyz), node_of_(node_of), slot_(nodes.size()) {
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      slot_[k] = nodes[k].ranks > 1 ? cuts_.size() : kFinal;
      if (nodes[k].ranks > 1) {
        cuts_.emplace_back();
        node_.push_back(k);
      }
    }
  }

  bool empty() const { return cuts_.empty(); }

  // Each cut's axis (the longest extent, the first on a tie, as bisect_domains), count and target.
  void measure(const std::vector<Node>& nodes) {
    const std::size_t m = cuts_.size();
    std::vector<double> extent(6 * m, kInfinity);  // lo and -hi per axis, in one min-reduction
    std::vector<std::uint64_t> counts(m, 0);
    for (std::size_t i = 0; i < node_of_.size(); ++i) {
      const std::size_t c = slot_[node_of_[i]];
      if (c == kFinal) continue;
      ++counts[c];
      for (std::size_t axis = 0; axis < 3; ++axis) {
        const double v = (*xyz_[axis])[i];
        extent[6 * c + axis] = std::min(extent[6 * c + axis], v);
        extent[6 * c + 3 + axis] = std::min(extent[6 * c + 3 + axis], -v);
      }
    }
    comm_.min(extent);
    comm_.sum(counts);
    for (std::size_t c = 0; c < m; ++c) {
      Cut& cut = cuts_[c];
      double longest = -1;
      for (int axis = 0; axis < 3; ++axis) {
        const double length = -extent[6 * c + 3 + ulen(axis)] - extent[6 * c + ulen(axis)];
        if (length > longest) {
          longest = length;
          cut.axis = axis;
        }
      }
      const Node& node = nodes[node_[c]];
      cut.count = counts[c];
      cut.target = cut.count * ulen(node.ranks / 2) / ulen(node.ranks);
      cut.low = std::nextafter(extent[6 * c + ulen(cut.axis)], -kInfinity);
      cut.high = -extent[6 * c + 3 + ulen(cut.axis)];
      cut.found = cut.count == 0;
    }
  }

  // The plane of each cut: the search of the header, all cuts in the same reductions.
  void find_planes() {
    const std::size_t m = cuts_.size();
    for (int round = 0; std::any_of(cuts_.begin(), cuts_.end(), [](const Cut& c) { return !c.found; });
         ++round) {
      if (round > 400) throw std::logic_error("bisect_domains_distributed: the plane search does not end");
      std::vector<double> next(m, kInfinity);  // min{v > low}
      for_each_searching([&](std::size_t c, double v) {
        if (v > cuts_[c].low) next[c] = std::min(next[c], v);
      });
      comm_.min(next);
      std::vector<double> mid(m);
      for (std::size_t c = 0; c < m; ++c) mid[c] = cuts_[c].low + 0.5 * (cuts_[c].high - cuts_[c].low);
      std::vector<std::uint64_t> at(2 * m, 0);  // #(v <= next), #(v <= mid)
      for_each_searching([&](std::size_t c, double v) {
        at[2 * c] += v <= next[c];
        at[2 * c + 1] += v <= mid[c];
      });
      comm_.sum(at);
      for (std::size_t c = 0; c < m; ++c) {
        Cut& cut = cuts_[c];
        if (cut.found) continue;
        if (at[2 * c] > cut.target) {
          cut.plane = next[c];
          cut.found = true;
          continue;
        }
        cut.low = next[c];
        if (at[2 * c + 1] > cut.target)
          cut.high = std::min(cut.high, mid[c]);
        else
          cut.low = std::max(cut.low, mid[c]);
      }
    }
  }

  // Where each cut goes, as bisect_domains places it: below the plane or just above it,
  // whichever leaves the closer count; a node without particles is halved.
  void place_cuts(const std::vector<Node>& nodes) {
    const std::size_t m = cuts_.size();
    std::vector<std::uint64_t> below_on(2 * m, 0);
    std::vector<double> above(m, kInfinity);
    for (std::size_t i = 0; i < node_of_.size(); ++i) {
      const std::size_t c = slot_[node_of_[i]];
      if (c == kFinal || cuts_[c].count == 0) continue;
      const double v = (*xyz_[cuts_[c].axis])[i];
      below_on[2 * c] += v < cuts_[c].plane;
      below_on[2 * c + 1] += v == cuts_[c].plane;
      if (v > cuts_[c].plane) above[c] = std::min(above[c], v);
    }
    comm_.sum(below_on);
    comm_.min(above);
    const auto gap = [](std::uint64_t a, std::uint64_t b) { return a > b ? a - b : b - a; };
    for (std::size_t c = 0; c < m; ++c) {
      Cut& cut = cuts_[c];
      if (cut.count == 0) {
        const DomainBox& box = nodes[node_[c]].box;
        const double lo = box.lo[cut.axis], hi = box.hi[cut.axis];
        cut.at = (lo > -kInfinity && hi < kInfinity) ? 0.5 * (lo + hi)
                                                     : (lo > -kInfinity ? lo : (hi < kInfinity ? hi : 0.0));
      } else {
        const std::uint64_t below = below_on[2 * c], on = below_on[2 * c + 1];
        cut.at = (above[c] < kInfinity && gap(below + on, cut.target) < gap(below, cut.target)) ? above[c]
                                                                                                : cut.plane;
      }
    }
  }

  // The next level's nodes (each cut node becomes its two halves) and each particle's node there.
  std::vector<Node> split(const std::vector<Node>& nodes, std::vector<std::uint32_t>& node_of) const {
    std::vector<Node> children;
    std::vector<std::uint32_t> first_child(nodes.size());
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      first_child[k] = static_cast<std::uint32_t>(children.size());
      const Node& node = nodes[k];
      if (slot_[k] == kFinal) {
        children.push_back(node);
        continue;
      }
      const Cut& cut = cuts_[slot_[k]];
      const int left_ranks = node.ranks / 2;
      Node left = node, right = node;
      left.box.hi[cut.axis] = cut.at;
      left.ranks = left_ranks;
      right.box.lo[cut.axis] = cut.at;
      right.rank = node.rank + left_ranks;
      right.ranks = node.ranks - left_ranks;
      children.push_back(left);
      children.push_back(right);
    }
    for (std::size_t i = 0; i < node_of.size(); ++i) {
      const std::uint32_t k = node_of[i];
      const std::size_t c = slot_[k];
      const bool goes_right = c != kFinal && !((*xyz_[cuts_[c].axis])[i] < cuts_[c].at);
      node_of[i] = first_child[k] + (goes_right ? 1u : 0u);
    }
    return children;
  }

 private:
  static constexpr std::size_t kFinal = ~std::size_t{0};  // a node of one rank: not cut

  // f(cut index, coordinate on its axis) for each particle whose cut is still searched.
  template <class F>
  void for_each_searching(F f) const {
    for (std::size_t i = 0; i < node_of_.size(); ++i) {
      const std::size_t c = slot_[node_of_[i]];
      if (c != kFinal && !cuts_[c].found) f(c, (*xyz_[cuts_[c].axis])[i]);
    }
  }

  const Communicator& comm_;
  const std::vector<double>* const (&xyz_)[3];
  const std::vector<std::uint32_t>& node_of_;
  std::vector<std::size_t> slot_;  // node -> its cut, or kFinal
  std::vector<std::size_t> node_;  // cut -> its node
  std::vector<Cut> cuts_;
};

}  // namespace

std::vector<DomainBox> bisect_domains_distributed(const Communicator& comm, const std::vector<double>& x,
                                                  const std::vector<double>& y, const std::vector<double>& z,
                                                  int domains) {
  if (domains < 1)
    throw std::invalid_argument(fmt::format("bisect_domains_distributed: {} domains; at least 1", domains));
  if (y.size() != x.size() || z.size() != x.size())
    throw std::invalid_argument("bisect_domains_distributed: x, y and z differ in length");
  const std::vector<double>* const xyz[3] = {&x, &y, &z};
  const DomainBox everything{{-kInfinity, -kInfinity, -kInfinity}, {kInfinity, kInfinity, kInfinity}};
  std::vector<Node> nodes{{everything, 0, domains}};
  std::vector<std::uint32_t> node_of(x.size(), 0);  // this rank's particles' nodes
  while (true) {
    Level level(comm, xyz, nodes, node_of);
    if (level.empty()) break;
    level.measure(nodes);
    level.find_planes();
    level.place_cuts(nodes);
    nodes = level.split(nodes, node_of);
  }
  std::vector<DomainBox> out(ulen(domains));
  for (const Node& node : nodes) out[ulen(node.rank)] = node.box;
  return out;
}

}  // namespace hvisim::parallel
