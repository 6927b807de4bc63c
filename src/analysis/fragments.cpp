// Fragments: union-find over the bonds, then one pass to accumulate each component's sums.
#include "analysis/fragments.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "analysis/proximity.hpp"
#include "analysis/union_find.hpp"

namespace hvisim::analysis {

std::vector<double> particle_masses(const io::Snapshot& s, const std::vector<double>& material_mass_kg) {
  std::vector<double> m(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto k = static_cast<std::size_t>(s.material[i]);
    if (s.material[i] < 0 || k >= material_mass_kg.size())
      throw std::runtime_error("snapshot material index without a particle mass");
    m[i] = material_mass_kg[k];
  }
  return m;
}

std::vector<std::uint32_t> connected_components(const io::Snapshot& s, double proximity_m) {
  UnionFind groups(s.size());
  for (std::size_t b = 0; b < s.bond_count(); ++b) groups.unite(s.bonds[2 * b], s.bonds[2 * b + 1]);
  if (proximity_m > 0.0)
    unite_close_pairs(s.size(), s.x_m.data(), s.y_m.data(), s.z_m.data(), proximity_m, groups);
  std::vector<std::uint32_t> root(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) root[i] = groups.find(static_cast<std::uint32_t>(i));
  return root;
}

Fragments measure_fragments(const io::Snapshot& s, const std::vector<std::uint32_t>& component,
                            const std::vector<double>& mass_kg, double particle_volume_m3,
                            std::size_t body_count) {
  const std::size_t n = s.size();
  constexpr std::uint32_t kUnset = std::numeric_limits<std::uint32_t>::max();
  // Number the components by first appearance, then accumulate.
  std::vector<std::uint32_t> number(n, kUnset);
  std::vector<std::uint32_t> provisional(n);
  std::vector<Fragment> list;
  std::vector<std::size_t> first_particle;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t& f = number[component[i]];
    if (f == kUnset) {
      f = static_cast<std::uint32_t>(list.size());
      Fragment fragment;
      fragment.mass_by_body_kg.assign(body_count, 0.0);
      fragment.min_m = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                        std::numeric_limits<double>::infinity()};
      fragment.max_m = {-fragment.min_m[0], -fragment.min_m[1], -fragment.min_m[2]};
      list.push_back(fragment);
      first_particle.push_back(i);
    }
    provisional[i] = f;
    Fragment& g = list[f];
    const double m = mass_kg[i];
    const std::array<double, 3> x{s.x_m[i], s.y_m[i], s.z_m[i]};
    const std::array<double, 3> v{s.vx_m_per_s[i], s.vy_m_per_s[i], s.vz_m_per_s[i]};
    g.particles += 1;
    g.mass_kg += m;
    for (int a = 0; a < 3; ++a) {
      g.centre_m[a] += m * x[a];
      g.velocity_m_per_s[a] += m * v[a];
      g.min_m[a] = std::min(g.min_m[a], x[a]);
      g.max_m[a] = std::max(g.max_m[a], x[a]);
    }
    const auto body = static_cast<std::size_t>(s.body[i]);
    if (body >= g.mass_by_body_kg.size()) g.mass_by_body_kg.resize(body + 1, 0.0);
    g.mass_by_body_kg[body] += m;
  }
  for (Fragment& g : list) {
    for (int a = 0; a < 3; ++a) {
      g.centre_m[a] /= g.mass_kg;
      g.velocity_m_per_s[a] /= g.mass_kg;
    }
    g.diameter_m = std::cbrt(6.0 * static_cast<double>(g.particles) * particle_volume_m3 / std::numbers::pi);
    g.main_body = static_cast<int>(std::max_element(g.mass_by_body_kg.begin(), g.mass_by_body_kg.end()) -
                                   g.mass_by_body_kg.begin());
  }
  // Order by decreasing mass, ties by first particle index.
  std::vector<std::uint32_t> order(list.size());
  for (std::uint32_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return list[a].mass_kg > list[b].mass_kg; });
  std::vector<std::uint32_t> rank(list.size());
  Fragments out;
  out.list.reserve(list.size());
  for (std::uint32_t r = 0; r < order.size(); ++r) {
    rank[order[r]] = r;
    out.list.push_back(std::move(list[order[r]]));
  }
  out.label.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.label[i] = rank[provisional[i]];
    out.total_mass_kg += mass_kg[i];
  }
  return out;
}

std::vector<std::size_t> cumulative_count_by_mass(const std::vector<Fragment>& list) {
  // list is sorted by decreasing mass: N(≥ m_k) = index of the last fragment with mass m_k, plus one.
  std::vector<std::size_t> count(list.size());
  for (std::size_t k = list.size(); k-- > 0;)
    count[k] = (k + 1 < list.size() && list[k + 1].mass_kg == list[k].mass_kg) ? count[k + 1] : k + 1;
  return count;
}

std::vector<std::size_t> cumulative_count_by_diameter(const std::vector<Fragment>& list) {
  std::vector<double> d(list.size());
  for (std::size_t k = 0; k < list.size(); ++k) d[k] = list[k].diameter_m;
  std::vector<double> sorted = d;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::size_t> count(list.size());
  for (std::size_t k = 0; k < list.size(); ++k)
    count[k] = static_cast<std::size_t>(sorted.end() - std::lower_bound(sorted.begin(), sorted.end(), d[k]));
  return count;
}

}  // namespace hvisim::analysis
