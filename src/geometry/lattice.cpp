#include "geometry/lattice.hpp"

#include <cmath>

namespace hvisim {

double lattice_layer_spacing_m(LatticeType lattice, double r0_m) {
  switch (lattice) {
    case LatticeType::fcc:
      return r0_m / std::sqrt(2.0);
    case LatticeType::hcp:
      return r0_m * std::sqrt(2.0 / 3.0);
  }
  return r0_m;
}

namespace {

bool in_box(Vec3 p, Vec3 lo, Vec3 hi, double tol) {
  return p.x >= lo.x - tol && p.x <= hi.x + tol && p.y >= lo.y - tol && p.y <= hi.y + tol &&
         p.z >= lo.z - tol && p.z <= hi.z + tol;
}

// Integer range [first, last] of k such that anchor + k * pitch lies in [lo, hi] (with tolerance).
void index_range(double anchor, double pitch, double lo, double hi, double tol, long& first, long& last) {
  first = static_cast<long>(std::ceil((lo - tol - anchor) / pitch));
  last = static_cast<long>(std::floor((hi + tol - anchor) / pitch));
}

void fcc_points(double r0, Vec3 anchor, Vec3 lo, Vec3 hi, double tol, const std::function<bool(Vec3)>& inside,
                std::vector<Vec3>& out) {
  const double h = r0 / std::sqrt(2.0);
  long i0, i1, j0, j1, l0, l1;
  index_range(anchor.x, h, lo.x, hi.x, tol, i0, i1);
  index_range(anchor.y, h, lo.y, hi.y, tol, j0, j1);
  index_range(anchor.z, h, lo.z, hi.z, tol, l0, l1);
  for (long l = l0; l <= l1; ++l)
    for (long j = j0; j <= j1; ++j)
      for (long i = i0; i <= i1; ++i) {
        if (((i + j + l) % 2 + 2) % 2 != 0) continue;
        const Vec3 p{anchor.x + static_cast<double>(i) * h, anchor.y + static_cast<double>(j) * h,
                     anchor.z + static_cast<double>(l) * h};
        if (in_box(p, lo, hi, tol) && inside(p)) out.push_back(p);
      }
}

// HCP: layer l has in-plane points (i + j/2) r0, j (sqrt3/2) r0, shifted by
// (r0/2, r0/(2 sqrt3)) on odd layers (B positions).
void hcp_points(double r0, Vec3 anchor, Vec3 lo, Vec3 hi, double tol, const std::function<bool(Vec3)>& inside,
                std::vector<Vec3>& out) {
  const double row = r0 * std::sqrt(3.0) / 2.0;
  const double dz = r0 * std::sqrt(2.0 / 3.0);
  long l0, l1, j0, j1;
  index_range(anchor.z, dz, lo.z, hi.z, tol, l0, l1);
  for (long l = l0; l <= l1; ++l) {
    const bool b_layer = ((l % 2) + 2) % 2 == 1;
    const double off_x = b_layer ? 0.5 * r0 : 0.0;
    const double off_y = b_layer ? r0 / (2.0 * std::sqrt(3.0)) : 0.0;
    const double z = anchor.z + static_cast<double>(l) * dz;
    index_range(anchor.y + off_y, row, lo.y, hi.y, tol, j0, j1);
    for (long j = j0; j <= j1; ++j) {
      const double y = anchor.y + off_y + static_cast<double>(j) * row;
      const double row_shift = anchor.x + off_x + 0.5 * r0 * static_cast<double>(j);
      long i0, i1;
      index_range(row_shift, r0, lo.x, hi.x, tol, i0, i1);
      for (long i = i0; i <= i1; ++i) {
        const Vec3 p{row_shift + static_cast<double>(i) * r0, y, z};
        if (in_box(p, lo, hi, tol) && inside(p)) out.push_back(p);
      }
    }
  }
}

}  // namespace

std::vector<Vec3> lattice_points_where(LatticeType lattice, double r0_m, Vec3 anchor, Vec3 lo, Vec3 hi,
                                       const std::function<bool(Vec3)>& inside) {
  std::vector<Vec3> out;
  const double tol = 1e-9 * r0_m;
  switch (lattice) {
    case LatticeType::fcc:
      fcc_points(r0_m, anchor, lo, hi, tol, inside, out);
      break;
    case LatticeType::hcp:
      hcp_points(r0_m, anchor, lo, hi, tol, inside, out);
      break;
  }
  return out;
}

std::vector<Vec3> lattice_points_in_box(LatticeType lattice, double r0_m, Vec3 anchor, Vec3 lo, Vec3 hi) {
  return lattice_points_where(lattice, r0_m, anchor, lo, hi, [](Vec3) { return true; });
}

}  // namespace hvisim
