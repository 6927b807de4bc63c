#include "validation/scenario_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace hvisim::validation {

std::string scenario_toml(const SphereScenario& s) {
  std::string out;
  for (const std::string& line : s.comment) out += line.empty() ? "#\n" : "# " + line + "\n";
  if (!s.comment.empty()) out += "\n";
  out += "[projectile]\nshape = \"sphere\"\n";
  out += fmt::format("diameter = {}  # m\n", s.diameter_m);
  out += fmt::format("material = \"{}\"\n", s.projectile_material);
  out += fmt::format("speed = {}  # m/s\n", s.speed_m_per_s);
  if (s.obliquity_rad != 0) out += fmt::format("obliquity = {}  # rad\n", s.obliquity_rad);
  for (std::size_t k = 0; k < s.plates.size(); ++k) {
    const PlateText& p = s.plates[k];
    out +=
        fmt::format("\n[[plate]]{}\n", k == 0 ? (s.plates.size() > 1 ? "  # bumper" : "") : "  # rear wall");
    out += fmt::format("thickness = {}  # m\n", p.thickness_m);
    out += fmt::format("width = {}  # m\n", p.width_m);
    if (k > 0) out += fmt::format("gap = {}  # m, from the previous plate's rear face\n", p.gap_m);
    out += fmt::format("material = \"{}\"\n", p.material);
  }
  out += "\n[model]\n";
  out += fmt::format("spacing = {}  # m\n", s.spacing_m);
  out += fmt::format("parameters = \"{}\"\n", parameter_source_name(s.parameters));
  out += fmt::format("bond = \"{}\"\n", bond_model_name(s.bond));
  out += "\n[run]\n";
  out += fmt::format("end_time = {}  # s after first contact\n", s.end_time_s);
  out +=
      fmt::format("snapshot_every = {}  # s\n", s.snapshot_every_s > 0 ? s.snapshot_every_s : s.end_time_s);
  return out;
}

long fcc_layers(double thickness_m, double spacing_m) {
  return std::max(1L, std::lround(thickness_m / (spacing_m / std::sqrt(2.0))));
}

}  // namespace hvisim::validation
