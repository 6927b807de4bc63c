#include "bench/bench_scene.hpp"

#include "dem/time_step.hpp"
#include "geometry/bodies.hpp"
#include "materials/materials.hpp"
#include "materials/model_parameters.hpp"

#include <fmt/format.h>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hvisim {
namespace {

// The deck's geometry in sigma; hvisim lays it out like any scenario.
constexpr double kSphereRadiusSigma = 16.0;
constexpr double kPlateWidthSigma = 140.0;
constexpr double kPlateThicknessSigma = 10.0;
constexpr double kSpeedSigmaPerTau = 5.0;

Scenario scene_geometry(double sigma_m, double speed_m_per_s, const std::string& material, double scale) {
  Scenario s;
  s.projectile.shape = ProjectileShape::sphere;
  s.projectile.diameter_m = 2 * kSphereRadiusSigma * sigma_m * scale;
  s.projectile.material = material;
  s.projectile.speed_m_per_s = speed_m_per_s;
  PlateSpec plate;
  plate.thickness_m = kPlateThicknessSigma * sigma_m * scale;
  plate.width_m = kPlateWidthSigma * sigma_m * scale;
  plate.material = material;
  s.plates.push_back(plate);
  s.model.spacing_m = kLjMinimumOverSigma * sigma_m;
  s.model.lattice = LatticeType::fcc;
  return s;
}

PlacedParticles place(const Scenario& s) {
  return place_bodies(lay_out_bodies(s), {0, 0}, s.model.spacing_m,
                      s.model.spacing_m * (1.0 + s.model.skin_fraction));
}

}  // namespace

BenchSceneKind parse_bench_scene(const std::string& name) {
  if (name == "aluminium") return BenchSceneKind::aluminium;
  if (name == "lammps") return BenchSceneKind::lammps;
  throw std::invalid_argument(fmt::format("unknown bench scene '{}': use aluminium or lammps", name));
}

BenchScene make_bench_scene(BenchSceneKind kind, std::size_t target_particles, BenchBonds bonds) {
  const double scale =
      target_particles == 0
          ? 1.0
          : std::cbrt(static_cast<double>(target_particles) / static_cast<double>(kReferenceParticles));
  BenchScene b;
  InteractionTable& t = b.table;
  if (kind == BenchSceneKind::lammps) {
    const double sigma = 1.0, epsilon = 1.0, mass = 1.0, failure_strain = 0.05;
    const Scenario s = scene_geometry(sigma, kSpeedSigmaPerTau, "Al6061-T6", scale);
    b.name = "lammps";
    b.description = fmt::format(
        "LJ units (sigma = 1 m, epsilon = 1 J, m = 1 kg): sphere R = {:.3g} sigma at {} sigma/tau into a "
        "{:.4g} x {:.4g} x {:.3g} sigma plate",
        0.5 * s.projectile.diameter_m, kSpeedSigmaPerTau, s.plates[0].width_m, s.plates[0].width_m,
        s.plates[0].thickness_m);
    ParticleModel m;
    m.material = "LJ";
    m.spacing_m = s.model.spacing_m;
    m.mass_kg = mass;
    m.epsilon_J = epsilon;
    m.sigma_m = sigma;
    m.stiffness_N_per_m = 72.0 * epsilon / (m.spacing_m * m.spacing_m);
    m.failure_strain = failure_strain;
    t = make_interaction_table({m}, b.skin_fraction);
    t.sigma_m = sigma;
    b.dt_s = 0.002;
    b.particles = place(s);
  } else {
    const MaterialProperties* al = find_material("Al6061-T6");
    if (!al) throw std::logic_error("built-in material Al6061-T6 missing");
    const double r0 = 1e-4;
    Scenario s = scene_geometry(r0 / kLjMinimumOverSigma, 5000.0, al->name, scale);
    // The derived LJ 12-6 model, as in every recorded benchmark (docs/performance.md); a
    // run's default takes the calibrated 10-5 set instead.
    s.model.parameters = ParameterSource::derived;
    const ParticleModel m = derive_particle_model(*al, s.model);
    b.name = "aluminium";
    b.description = fmt::format(
        "Al 6061-T6, r0 = {:.3g} mm: sphere D = {:.3g} mm at 5 km/s into a {:.3g} x {:.3g} x {:.3g} mm plate",
        r0 * 1e3, s.projectile.diameter_m * 1e3, s.plates[0].width_m * 1e3, s.plates[0].width_m * 1e3,
        s.plates[0].thickness_m * 1e3);
    t = make_interaction_table({m}, b.skin_fraction);
    b.dt_s =
        choose_time_step(t, s.projectile.speed_m_per_s, s.model.dt_safety, s.model.max_step_fraction).dt_s;
    b.particles = place(s);
  }
  if (bonds == BenchBonds::unbreakable) {
    // r > r_fail never holds: the slot loops' failure test is r^2 > r_fail^2.
    for (double& r : t.failure_length_m) r = std::numeric_limits<double>::infinity();
    b.name += "-unbreakable";
  }
  if (bonds == BenchBonds::none) {
    b.particles.bonds.resize(b.particles.state.size());
    b.particles.bond_count = 0;
    b.name += "-no-bonds";
  }
  return b;
}

}  // namespace hvisim
