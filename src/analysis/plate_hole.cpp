// find_hole: disc stamping onto a raster, 4-connected flood fill of the uncovered cells,
// Feret widths of the chosen region.
#include "analysis/plate_hole.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace hvisim::analysis {
namespace {

constexpr double kMaxCells = 2.0e7;  // the cell grows if a plate would need a larger raster

struct Raster {
  double x0 = 0.0, y0 = 0.0, cell = 0.0;
  long nx = 0, ny = 0;
  std::vector<std::uint8_t> covered;
  std::size_t at(long i, long j) const { return static_cast<std::size_t>(j * nx + i); }
};

Raster cover(const std::vector<std::array<double, 2>>& points, double radius, double cell) {
  double xmin = std::numeric_limits<double>::infinity(), ymin = xmin, xmax = -xmin, ymax = -xmin;
  for (const auto& p : points) {
    xmin = std::min(xmin, p[0]);
    xmax = std::max(xmax, p[0]);
    ymin = std::min(ymin, p[1]);
    ymax = std::max(ymax, p[1]);
  }
  const double pad = radius + 2.0 * cell;
  xmin -= pad;
  ymin -= pad;
  xmax += pad;
  ymax += pad;
  const double area_cells = (xmax - xmin) * (ymax - ymin) / (cell * cell);
  if (area_cells > kMaxCells) cell *= std::sqrt(area_cells / kMaxCells);
  Raster r;
  r.x0 = xmin;
  r.y0 = ymin;
  r.cell = cell;
  r.nx = static_cast<long>(std::ceil((xmax - xmin) / cell));
  r.ny = static_cast<long>(std::ceil((ymax - ymin) / cell));
  r.covered.assign(static_cast<std::size_t>(r.nx * r.ny), 0);
  const long reach = static_cast<long>(std::ceil(radius / cell)) + 1;
  const double r2 = radius * radius;
  for (const auto& p : points) {
    const long ci = static_cast<long>(std::floor((p[0] - r.x0) / cell));
    const long cj = static_cast<long>(std::floor((p[1] - r.y0) / cell));
    for (long j = std::max(0L, cj - reach); j <= std::min(r.ny - 1, cj + reach); ++j) {
      const double dy = r.y0 + (static_cast<double>(j) + 0.5) * cell - p[1];
      for (long i = std::max(0L, ci - reach); i <= std::min(r.nx - 1, ci + reach); ++i) {
        const double dx = r.x0 + (static_cast<double>(i) + 0.5) * cell - p[0];
        if (dx * dx + dy * dy <= r2) r.covered[r.at(i, j)] = 1;
      }
    }
  }
  return r;
}

struct Region {
  std::vector<std::size_t> cells;
  bool touches_border = false;
};

// Labels the uncovered regions (4-connected). label: per cell, region index + 1, 0 = covered.
std::vector<Region> regions(const Raster& r, std::vector<std::uint32_t>& label) {
  label.assign(r.covered.size(), 0);
  std::vector<Region> out;
  std::vector<std::size_t> stack;
  for (std::size_t start = 0; start < r.covered.size(); ++start) {
    if (r.covered[start] || label[start] != 0) continue;
    Region region;
    const auto id = static_cast<std::uint32_t>(out.size() + 1);
    label[start] = id;
    stack.push_back(start);
    while (!stack.empty()) {
      const std::size_t c = stack.back();
      stack.pop_back();
      region.cells.push_back(c);
      const long i = static_cast<long>(c % static_cast<std::size_t>(r.nx));
      const long j = static_cast<long>(c / static_cast<std::size_t>(r.nx));
      if (i == 0 || j == 0 || i == r.nx - 1 || j == r.ny - 1) region.touches_border = true;
      const std::array<std::array<long, 2>, 4> steps{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};
      for (const auto& s : steps) {
        const long a = i + s[0], b = j + s[1];
        if (a < 0 || b < 0 || a >= r.nx || b >= r.ny) continue;
        const std::size_t n = r.at(a, b);
        if (r.covered[n] || label[n] != 0) continue;
        label[n] = id;
        stack.push_back(n);
      }
    }
    out.push_back(std::move(region));
  }
  return out;
}

}  // namespace

Hole find_hole(const std::vector<std::array<double, 2>>& points, std::array<double, 2> aim_m,
               const HoleOptions& options) {
  Hole hole;
  if (points.empty() || !(options.spacing_m > 0.0)) return hole;
  const double radius = options.cover_factor * options.spacing_m;
  const Raster r = cover(points, radius, options.cell_factor * options.spacing_m);
  std::vector<std::uint32_t> label;
  const std::vector<Region> all = regions(r, label);

  // The region at the aim point, else the largest enclosed one (at least one r0² in area).
  const Region* chosen = nullptr;
  const long ai = static_cast<long>(std::floor((aim_m[0] - r.x0) / r.cell));
  const long aj = static_cast<long>(std::floor((aim_m[1] - r.y0) / r.cell));
  if (ai >= 0 && aj >= 0 && ai < r.nx && aj < r.ny && label[r.at(ai, aj)] != 0)
    chosen = &all[label[r.at(ai, aj)] - 1];
  if (chosen == nullptr) {
    const double min_cells = options.spacing_m * options.spacing_m / (r.cell * r.cell);
    for (const Region& region : all) {
      if (region.touches_border || static_cast<double>(region.cells.size()) < min_cells) continue;
      if (chosen == nullptr || region.cells.size() > chosen->cells.size()) chosen = &region;
    }
  }
  if (chosen == nullptr) return hole;

  hole.found = true;
  hole.open_to_edge = chosen->touches_border;
  std::vector<std::array<double, 2>> centres;
  centres.reserve(chosen->cells.size());
  for (const std::size_t c : chosen->cells) {
    const double x = r.x0 + (static_cast<double>(c % static_cast<std::size_t>(r.nx)) + 0.5) * r.cell;
    const double y = r.y0 + (static_cast<double>(c / static_cast<std::size_t>(r.nx)) + 0.5) * r.cell;
    centres.push_back({x, y});
    hole.centre_m[0] += x;
    hole.centre_m[1] += y;
  }
  hole.centre_m[0] /= static_cast<double>(centres.size());
  hole.centre_m[1] /= static_cast<double>(centres.size());

  // The region's edge sits cover_radius from the edge particles; the material's edge is r0/2 from them.
  const double grow = radius - 0.5 * options.spacing_m;
  const double raw_area = static_cast<double>(centres.size()) * r.cell * r.cell;
  const double raw_diameter = std::sqrt(4.0 * raw_area / std::numbers::pi);
  hole.diameter_m = raw_diameter + 2.0 * grow;
  hole.area_m2 = std::numbers::pi * hole.diameter_m * hole.diameter_m / 4.0;
  double min_width = std::numeric_limits<double>::infinity(), max_width = 0.0;
  for (int k = 0; k < 180; ++k) {
    const double angle = static_cast<double>(k) * std::numbers::pi / 180.0;
    const double ux = std::cos(angle), uy = std::sin(angle);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& p : centres) {
      const double s = p[0] * ux + p[1] * uy;
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    const double width = hi - lo + r.cell + 2.0 * grow;
    min_width = std::min(min_width, width);
    max_width = std::max(max_width, width);
  }
  hole.min_extent_m = min_width;
  hole.max_extent_m = max_width;
  return hole;
}

}  // namespace hvisim::analysis
