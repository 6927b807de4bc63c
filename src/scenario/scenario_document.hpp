// Turning a parsed scenario file (a TOML table) into a Scenario: the top-level layout of sections,
// then each section, then the checks between sections.
#pragma once

#include <filesystem>

#include <toml++/toml.h>

#include "scenario/diagnostics.hpp"
#include "scenario/scenario.hpp"

namespace hvisim {

// Problems are reported to diagnostics; the returned Scenario is only meaningful if there were none.
Scenario read_scenario(const toml::table& root, const std::filesystem::path& default_output_dir,
                       const std::filesystem::path& base_dir, Diagnostics& diagnostics);

}  // namespace hvisim
