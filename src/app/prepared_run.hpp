// Loading a scenario and building everything a run needs, shared by `run` and `check`.
#pragma once

#include "app/run_plan.hpp"
#include "dem/system_builder.hpp"
#include "scenario/scenario.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hvisim {

struct PreparedRun {
  Scenario scenario;
  BuiltSystem system;
  RunPlan plan;
};

// Throws ScenarioError for bad input (the caller exits with code 2).
PreparedRun prepare_run(const std::filesystem::path& scenario_file,
                        const std::vector<std::string>& overrides);

}  // namespace hvisim
