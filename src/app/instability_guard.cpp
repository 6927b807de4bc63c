#include "app/instability_guard.hpp"

#include <fmt/format.h>

#include <cmath>

namespace hvisim {
namespace {

constexpr const char* kLikelyCause =
    "likely cause: the time step is too large for this speed (lower model.dt_safety or run.dt)";

std::string where(const ParticleState& s, std::size_t i, const std::vector<std::string>& body_names) {
  const auto body = static_cast<std::size_t>(s.body[i]);
  return fmt::format("particle {} ({}, started at x = {:.4g}, y = {:.4g}, z = {:.4g} mm)", s.id[i],
                     body < body_names.size() ? body_names[body] : "?", s.x0_m[i] * 1e3, s.y0_m[i] * 1e3,
                     s.z0_m[i] * 1e3);
}

}  // namespace

std::optional<std::string> find_instability(const Simulation& sim, const EnergyAudit& audit,
                                            double initial_energy_J, double max_energy_drift,
                                            const std::vector<std::string>& body_names) {
  const auto [closest, distance_m] = sim.closest_pair();
  return find_instability(
      GuardedState{sim.state(), sim.steps_done(), sim.time_s(), sim.table().r0_m, closest, distance_m}, audit,
      initial_energy_J, max_energy_drift, body_names);
}

bool audit_looks_unstable(const EnergyAudit& audit, bool any_non_finite, std::size_t particles, double r0_m,
                          double initial_energy_J, double max_energy_drift) {
  const double drift = std::abs(audit.total_J - initial_energy_J) / std::abs(initial_energy_J);
  return any_non_finite || (particles > 1 && audit.min_pair_distance_m < kMinPairDistanceOverR0 * r0_m) ||
         !(drift <= max_energy_drift);
}

std::optional<std::string> find_instability(const GuardedState& g, const EnergyAudit& audit,
                                            double initial_energy_J, double max_energy_drift,
                                            const std::vector<std::string>& body_names) {
  const ParticleState& s = g.state;
  const std::string step = fmt::format("step {} (t = {:.4g} us)", g.step, g.time_s * 1e6);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool finite = std::isfinite(s.x_m[i]) && std::isfinite(s.y_m[i]) && std::isfinite(s.z_m[i]) &&
                        std::isfinite(s.vx_m_per_s[i]) && std::isfinite(s.vy_m_per_s[i]) &&
                        std::isfinite(s.vz_m_per_s[i]);
    if (!finite)
      return fmt::format("{}: {} has a non-finite position or velocity; {}", step, where(s, i, body_names),
                         kLikelyCause);
  }
  const double r0 = g.r0_m;
  if (s.size() > 1 && g.closest_distance_m < kMinPairDistanceOverR0 * r0)
    return fmt::format("{}: {} came to {:.3f} r0 of a neighbour (limit {} r0); {}", step,
                       where(s, g.closest, body_names), g.closest_distance_m / r0, kMinPairDistanceOverR0,
                       kLikelyCause);
  const double drift = std::abs(audit.total_J - initial_energy_J) / std::abs(initial_energy_J);
  if (!(drift <= max_energy_drift)) {
    std::size_t fastest = 0;
    double v2_max = -1;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double v2 = s.vx_m_per_s[i] * s.vx_m_per_s[i] + s.vy_m_per_s[i] * s.vy_m_per_s[i] +
                        s.vz_m_per_s[i] * s.vz_m_per_s[i];
      if (v2 > v2_max) v2_max = v2, fastest = i;
    }
    return fmt::format(
        "{}: total energy changed by {:.3g} of its initial value (limit run.max_energy_drift = "
        "{}); the fastest is {} at {:.4g} km/s; {}",
        step, drift, max_energy_drift, where(s, fastest, body_names), std::sqrt(std::max(v2_max, 0.0)) * 1e-3,
        kLikelyCause);
  }
  return std::nullopt;
}

}  // namespace hvisim
