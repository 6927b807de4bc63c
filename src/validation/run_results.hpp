// What the validation cases read from a finished run folder: analysis.json (docs/analysis.md).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace hvisim::validation {

// RUN_DIR/analysis.json; throws std::runtime_error naming the file when it is missing or bad.
nlohmann::json read_analysis(const std::filesystem::path& run_dir);

// The number at a '/'-separated path ("bumper_hole/diameter_m"), or empty.
std::optional<double> number_at(const nlohmann::json& j, const std::string& path);

// The rear-wall verdict of the Whipple criterion: any plate after the bumper perforated or
// shedding detached spall (docs/whipple.md). Empty with fewer than two plates.
std::optional<bool> rear_wall_failed(const nlohmann::json& analysis);

// The largest projectile fragment's velocity along the shot line (negative: it rebounds).
std::optional<double> residual_velocity_along_shot_m_per_s(const nlohmann::json& analysis);

// The centre-of-mass velocity along the shot line of the debris cloud's `part` ("all",
// "projectile" or "bumper" material: analysis.json debris_cloud), whatever its fragments.
std::optional<double> cloud_velocity_along_shot_m_per_s(const nlohmann::json& analysis, const char* part);

}  // namespace hvisim::validation
