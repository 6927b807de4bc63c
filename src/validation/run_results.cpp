#include "validation/run_results.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace hvisim::validation {

nlohmann::json read_analysis(const std::filesystem::path& run_dir) {
  const std::filesystem::path file = run_dir / "analysis.json";
  std::ifstream in(file);
  if (!in) throw std::runtime_error(fmt::format("{}: missing", file.string()));
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(fmt::format("{}: not JSON: {}", file.string(), e.what()));
  }
}

std::optional<double> number_at(const nlohmann::json& j, const std::string& path) {
  const nlohmann::json* at = &j;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    const std::string key = path.substr(start, end - start);
    if (!at->is_object() || !at->contains(key)) return std::nullopt;
    at = &(*at)[key];
    start = end + 1;
  }
  if (at->is_boolean()) return at->get<bool>() ? 1.0 : 0.0;
  if (!at->is_number()) return std::nullopt;
  return at->get<double>();
}

std::optional<bool> rear_wall_failed(const nlohmann::json& analysis) {
  if (!analysis.contains("rear_walls") || !analysis["rear_walls"].is_array() ||
      analysis["rear_walls"].empty())
    return std::nullopt;
  bool failed = false;
  for (const auto& w : analysis["rear_walls"])
    failed = failed || w.value("perforated", false) || w.value("detached_spall", false);
  return failed;
}

namespace {

// A velocity vector's component along the shot line (in the x-z plane at the obliquity).
std::optional<double> along_shot(const nlohmann::json& analysis, const nlohmann::json& v) {
  if (!v.is_array() || v.size() != 3) return std::nullopt;
  const double t = number_at(analysis, "impact/obliquity_rad").value_or(0.0);
  return v[0].get<double>() * std::sin(t) + v[2].get<double>() * std::cos(t);
}

}  // namespace

std::optional<double> residual_velocity_along_shot_m_per_s(const nlohmann::json& analysis) {
  if (!analysis.contains("projectile") || !analysis["projectile"].contains("residual_velocity_vector_m_s"))
    return std::nullopt;
  return along_shot(analysis, analysis["projectile"]["residual_velocity_vector_m_s"]);
}

std::optional<double> cloud_velocity_along_shot_m_per_s(const nlohmann::json& analysis, const char* part) {
  if (!analysis.contains("debris_cloud") || !analysis["debris_cloud"].contains(part) ||
      !analysis["debris_cloud"][part].contains("com_velocity_m_s"))
    return std::nullopt;
  return along_shot(analysis, analysis["debris_cloud"][part]["com_velocity_m_s"]);
}

}  // namespace hvisim::validation
