// The open area in a layer of particles seen along the plate normal (z), on a raster.
//
// Each particle covers a disc of radius `cover_radius_m` around its centre (in x, y); the
// raster cells not covered form regions. The hole is the uncovered region that contains the
// aim point, or else the largest region enclosed by material (one that does not reach the
// raster's border). Measures, with cell size c:
//   area A = (number of cells) · c², then the edge is moved out by cover_radius − r0/2 so that it
//   lies a particle radius from the edge particles' centres;
//   equivalent diameter D = √(4A/π);
//   extents: the caliper (Feret) widths of the region over 180 directions, each + c (the cell),
//   min_extent and max_extent the smallest and largest (a circle gives D twice, an ellipse its axes).
#pragma once

#include <array>
#include <vector>

namespace hvisim::analysis {

struct Hole {
  bool found = false;
  bool open_to_edge = false;  // the region reaches the border: the plate is cut through to its edge
  double area_m2 = 0.0;
  double diameter_m = 0.0;
  double min_extent_m = 0.0;
  double max_extent_m = 0.0;
  std::array<double, 2> centre_m{};  // centroid of the region
};

struct HoleOptions {
  double spacing_m = 0.0;     // r0
  double cover_factor = 0.8;  // cover radius / r0 (a square FCC layer leaves gaps of r0/√2 between centres)
  double cell_factor = 0.25;  // raster cell / r0
};

// points: (x, y) of the particles of the layer, in m. aim_m: where the shot line crosses it.
Hole find_hole(const std::vector<std::array<double, 2>>& points, std::array<double, 2> aim_m,
               const HoleOptions& options);

}  // namespace hvisim::analysis
