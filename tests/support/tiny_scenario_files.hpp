// The scenario files (TOML text) of the small impacts that the command-line, study and
// validation tests run: each takes a second or two on one core.
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hvisim::testing {

// 1.6 mm sphere through a 0.4 mm plate at 4 km/s, 0.2 mm spacing: about 2,500 particles.
constexpr const char* kTinyScenario = R"(
[projectile]
diameter = "1.6 mm"
material = "Al2017-T4"
speed = "4 km/s"

[[plate]]
thickness = "0.4 mm"
width = "4 mm"
material = "Al6061-T6"

[model]
spacing = "0.2 mm"

[run]
end_time = "0.3 us"
snapshot_every = "0.1 us"
)";

// kTinyScenario with a rear wall 2 mm behind the bumper, reached after about 0.3 us: the
// text of tiny_whipple.toml, which the MPI run check (a shell script) runs too.
inline std::string tiny_whipple_scenario() {
  std::ifstream in(HVISIM_SOURCE_DIR "/tests/support/tiny_whipple.toml");
  if (!in) throw std::runtime_error("cannot read " HVISIM_SOURCE_DIR "/tests/support/tiny_whipple.toml");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace hvisim::testing
