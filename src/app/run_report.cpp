#include "app/run_report.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>
#include <cmath>
#include <sstream>

namespace hvisim {
namespace {

// ", cavitation strain E" and, with a cavitation time, ", cavitation time T ns (exponent L)".
std::string deviatoric_cavitation_text(const nlohmann::json& m) {
  std::string text = fmt::format(", cavitation strain {:.4g}", m.value("cavitation_strain", 0.0));
  if (const double tau_s = m.value("cavitation_time_s", 0.0); tau_s > 0)
    text += fmt::format(", cavitation time {:.4g} ns (exponent {:g})", tau_s * 1e9,
                        m.value("cavitation_exponent", 2.0));
  return text;
}

}  // namespace

nlohmann::json describe_run(const Scenario& scenario, const BuiltSystem& system, const RunPlan& plan) {
  nlohmann::json d;
  d["particles"] = system.state.size();
  d["bonds"] = system.bond_count;
  d["spacing_m"] = scenario.model.spacing_m;
  d["lattice"] = scenario.model.lattice == LatticeType::fcc ? "fcc" : "hcp";
  for (const BodySummary& b : system.bodies) {
    nlohmann::json jb;
    jb["name"] = b.name;
    jb["material"] = b.material;
    jb["particles"] = b.particles;
    jb["fixed_particles"] = b.fixed_particles;
    jb["bonds"] = b.bonds;
    jb["mass_kg"] = b.mass_kg;
    jb["nominal_mass_kg"] = b.nominal_mass_kg;
    if (b.name != "projectile") {
      jb["front_z_m"] = b.front_z_m;
      jb["modelled_thickness_m"] = b.rear_z_m - b.front_z_m;
    }
    d["bodies"].push_back(jb);
  }
  for (const ParticleModel& m : system.materials) {
    nlohmann::json jm;
    jm["material"] = m.material;
    jm["particle_mass_kg"] = m.mass_kg;
    jm["stiffness_N_per_m"] = m.stiffness_N_per_m;
    jm["epsilon_J"] = m.epsilon_J;
    jm["sigma_m"] = m.sigma_m;
    jm["mie_n"] = m.mie_n;
    jm["mie_m"] = m.mie_m;
    jm["parameters"] = m.from_calibrated_set ? "calibrated" : "derived";
    jm["bond_model"] = bond_model_name(m.bond);
    jm["failure_strain"] = m.failure_strain;
    jm["yield_strain"] = m.yield_strain;
    jm["hardening"] = m.hardening;
    jm["cavitation_strain"] = m.cavitation_strain;
    jm["cavitation_time_s"] = m.cavitation_time_s;
    jm["cavitation_exponent"] = m.cavitation_exponent;
    d["materials"].push_back(jm);
  }
  d["dt_s"] = plan.dt_s;
  d["dt_explicit"] = plan.dt_explicit;
  d["dt_auto_s"] = plan.automatic.dt_s;
  d["dt_stiffness_limit_s"] = plan.automatic.stiffness_limit_s;
  d["dt_kinematic_limit_s"] = plan.automatic.kinematic_limit_s;
  d["dt_limited_by"] = plan.automatic.limited_by;
  d["closest_approach_estimate_m"] = plan.automatic.closest_approach_m;
  d["max_stiffness_N_per_m"] = plan.automatic.max_stiffness_N_per_m;
  d["contact_time_s"] = plan.contact_time_s;
  d["total_time_s"] = plan.total_time_s;
  d["steps"] = plan.steps;
  d["snapshot_every_steps"] = plan.snapshot_every_steps;
  d["energy_every_steps"] = plan.energy_every_steps;
  d["checkpoint_every_steps"] = plan.checkpoint_every_steps;
  d["memory_estimate_bytes"] = plan.memory_bytes_estimate;
  d["particle_steps"] = static_cast<double>(system.state.size()) * static_cast<double>(plan.steps);
  return d;
}

std::string describe_run_text(const nlohmann::json& d) {
  std::string out;
  out += fmt::format("particles {}  bonds {}  spacing {:.4g} mm  lattice {}\n",
                     d["particles"].get<std::size_t>(), d["bonds"].get<std::uint64_t>(),
                     d["spacing_m"].get<double>() * 1e3, d["lattice"].get<std::string>());
  for (const auto& b : d["bodies"]) {
    // A lattice body's mass comes in whole particles: whole layers for a plate, whole shells of
    // lattice points for a sphere (a sphere exactly 6 particles across is 11 % heavy).
    const double mass = b["mass_kg"].get<double>(), nominal = b["nominal_mass_kg"].get<double>();
    const double off = nominal > 0 ? mass / nominal - 1 : 0;
    out += fmt::format("  {:<11} {:<10} {:>9} particles {:>10} bonds  mass {:.4g} g (nominal {:.4g} g{}){}\n",
                       b["name"].get<std::string>(), b["material"].get<std::string>(),
                       b["particles"].get<std::size_t>(), b["bonds"].get<std::uint64_t>(), mass * 1e3,
                       nominal * 1e3, std::abs(off) >= 0.01 ? fmt::format(", {:+.1f} %", 100 * off) : "",
                       b["fixed_particles"].get<std::size_t>() > 0
                           ? fmt::format(", {} clamped", b["fixed_particles"].get<std::size_t>())
                           : "");
  }
  for (const auto& m : d["materials"]) {
    out += fmt::format(
        "  {:<10} m = {:.4g} kg  k = {:.4g} N/m  eps = {:.4g} J  sigma = {:.4g} m  repulsion {}-{}  ({})\n",
        m["material"].get<std::string>(), m["particle_mass_kg"].get<double>(),
        m["stiffness_N_per_m"].get<double>(), m["epsilon_J"].get<double>(), m["sigma_m"].get<double>(),
        m["mie_n"].get<double>(), m["mie_m"].get<double>(),
        m.value("parameters", "derived") == "calibrated" ? "calibrated set" : "derived");
    const std::string bond = m["bond_model"].get<std::string>();
    if (bond == "brittle")
      out += fmt::format("  {:<10} brittle bond: failure strain {:.4g}\n", "",
                         m["failure_strain"].get<double>());
    else
      out += fmt::format("  {:<10} {} bond: yield strain {:.4g}, hardening {:.4g}, failure strain {:.4g}{}\n",
                         "", bond, m["yield_strain"].get<double>(), m["hardening"].get<double>(),
                         m["failure_strain"].get<double>(),
                         bond == "deviatoric" ? deviatoric_cavitation_text(m) : std::string());
  }
  out += fmt::format(
      "dt {:.4g} ns ({}; stiffness limit {:.4g} ns, kinematic limit {:.4g} ns)\n",
      d["dt_s"].get<double>() * 1e9,
      d["dt_explicit"].get<bool>() ? "explicit" : "auto, limited by " + d["dt_limited_by"].get<std::string>(),
      d["dt_stiffness_limit_s"].get<double>() * 1e9, d["dt_kinematic_limit_s"].get<double>() * 1e9);
  out += fmt::format("steps {}  simulated {:.4g} us (contact after {:.3g} ns)  particle-steps {:.3g}\n",
                     d["steps"].get<std::int64_t>(), d["total_time_s"].get<double>() * 1e6,
                     d["contact_time_s"].get<double>() * 1e9, d["particle_steps"].get<double>());
  out += fmt::format("memory estimate {:.1f} MiB\n",
                     d["memory_estimate_bytes"].get<double>() / (1024.0 * 1024.0));
  return out;
}

namespace {

toml::table to_toml(const nlohmann::json& j);

toml::array to_toml_array(const nlohmann::json& j) {
  toml::array a;
  for (const auto& e : j) {
    if (e.is_object())
      a.push_back(to_toml(e));
    else if (e.is_string())
      a.push_back(e.get<std::string>());
    else if (e.is_number_integer())
      a.push_back(e.get<std::int64_t>());
    else if (e.is_number())
      a.push_back(e.get<double>());
  }
  return a;
}

toml::table to_toml(const nlohmann::json& j) {
  toml::table t;
  for (const auto& [key, value] : j.items()) {
    if (value.is_object())
      t.insert(key, to_toml(value));
    else if (value.is_array())
      t.insert(key, to_toml_array(value));
    else if (value.is_boolean())
      t.insert(key, value.get<bool>());
    else if (value.is_string())
      t.insert(key, value.get<std::string>());
    else if (value.is_number_integer() || value.is_number_unsigned())
      t.insert(key, value.get<std::int64_t>());
    else if (value.is_number())
      t.insert(key, value.get<double>());
  }
  return t;
}

}  // namespace

std::string describe_run_toml(const nlohmann::json& d) {
  toml::table root;
  root.insert("derived", to_toml(d));
  std::ostringstream os;
  os << "# Derived by hvisim from the values above (SI units); informational, ignored when read back.\n";
  os << root << "\n";
  return os.str();
}

}  // namespace hvisim
