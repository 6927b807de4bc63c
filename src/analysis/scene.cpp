// read_scene: the [projectile] and [derived] tables of a resolved scenario, via toml++.
#include "analysis/scene.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <stdexcept>

namespace hvisim::analysis {

std::array<double, 3> Scene::shot_direction() const {
  return {std::sin(obliquity_rad), 0.0, std::cos(obliquity_rad)};
}

double Scene::layer_spacing_m() const {
  return hcp ? spacing_m * std::sqrt(2.0 / 3.0) : spacing_m / std::sqrt(2.0);
}

double Scene::particle_volume_m3() const { return spacing_m * spacing_m * spacing_m / std::sqrt(2.0); }

namespace {

double number(const toml::node_view<const toml::node>& node, const std::filesystem::path& file,
              std::string_view key) {
  if (const auto v = node.value<double>()) return *v;
  throw std::runtime_error(fmt::format("{}: missing or non-numeric '{}'", file.string(), key));
}

}  // namespace

Scene read_scene(const std::filesystem::path& resolved_toml) {
  toml::table root;
  try {
    root = toml::parse_file(resolved_toml.string());
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(fmt::format("cannot read {}: {}", resolved_toml.string(), e.what()));
  }
  const toml::table& t = root;
  Scene s;
  const auto derived = t["derived"];
  s.spacing_m = number(derived["spacing_m"], resolved_toml, "derived.spacing_m");
  s.hcp = derived["lattice"].value_or(std::string("fcc")) == "hcp";
  const auto projectile = t["projectile"];
  s.impact_speed_m_per_s = number(projectile["speed"], resolved_toml, "projectile.speed");
  s.obliquity_rad = projectile["obliquity"].value_or(0.0);
  if (const auto d = projectile["diameter"].value<double>())
    s.projectile_diameter_m = *d;
  else if (const auto size = projectile["size"].as_array(); size != nullptr && !size->empty())
    s.projectile_diameter_m = (*size)[0].value_or(0.0);
  else if (const auto edge = projectile["size"].value<double>())
    s.projectile_diameter_m = *edge;

  const toml::array* bodies = derived["bodies"].as_array();
  if (bodies == nullptr)
    throw std::runtime_error(fmt::format("{}: no [[derived.bodies]]", resolved_toml.string()));
  int index = 0;
  for (const toml::node& node : *bodies) {
    const toml::table* b = node.as_table();
    if (b == nullptr) continue;
    const auto bonds = (*b)["bonds"].value_or(std::int64_t{0});
    if (index == 0) {
      s.projectile_bonds_initial = bonds;
    } else {
      PlateGeometry plate;
      plate.name = (*b)["name"].value_or(fmt::format("plate{}", index));
      plate.body = index;
      plate.front_z_m = number((*b)["front_z_m"], resolved_toml, "derived.bodies.front_z_m");
      plate.rear_z_m = plate.front_z_m + number((*b)["modelled_thickness_m"], resolved_toml,
                                                "derived.bodies.modelled_thickness_m");
      plate.bonds_initial = bonds;
      s.plates.push_back(plate);
    }
    ++index;
  }
  if (const toml::array* materials = derived["materials"].as_array()) {
    for (const toml::node& node : *materials) {
      if (const toml::table* m = node.as_table())
        s.material_mass_kg.push_back(number((*m)["particle_mass_kg"], resolved_toml, "particle_mass_kg"));
    }
  }
  return s;
}

}  // namespace hvisim::analysis
