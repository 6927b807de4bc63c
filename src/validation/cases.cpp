#include "validation/cases.hpp"

namespace hvisim::validation {

const std::vector<CaseSpec>& validation_cases() {
  static const std::vector<CaseSpec> cases{
      {"hugoniot", "Shock Hugoniot of the particle model against Us = c0 + s up", run_hugoniot_case},
      {"spall", "Spall strength of the calibrated sets, ductile and deviatoric bonds", run_spall_case},
      {"cranfield", "Cranfield 11 mm sphere on 3.2 mm Al 2024-T3 at 500 and 817 m/s (FE and DE results)",
       run_cranfield_case},
      {"single_wall", "Single Al walls against the JSC damage rules: perforation, detached spall, none",
       run_single_wall_case},
      {"whipple_dev", "Development Whipple tests: rear-wall P/NP, next to the JSC equation",
       run_whipple_case},
      {"debris_speed", "Debris leading-edge speed behind a thin bumper near 7 km/s", run_debris_speed_case},
      {"resolution", "Hole diameter and projectile velocities at several spacings", run_resolution_case},
  };
  return cases;
}

std::string validation_case_names() {
  std::string out;
  for (const CaseSpec& c : validation_cases()) out += (out.empty() ? "" : ", ") + c.name;
  return out;
}

}  // namespace hvisim::validation
