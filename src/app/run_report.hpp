// Text and JSON descriptions of a prepared run: used by `hvisim check`, the
// header of `hvisim run`, the [derived] table of scenario.resolved.toml and summary.json.
#pragma once

#include "app/run_plan.hpp"
#include "dem/system_builder.hpp"
#include "scenario/scenario.hpp"

#include <nlohmann/json.hpp>
#include <string>

namespace hvisim {

nlohmann::json describe_run(const Scenario& scenario, const BuiltSystem& system, const RunPlan& plan);
std::string describe_run_text(const nlohmann::json& description);
// TOML text of a [derived] table with the same content (informational; ignored when read back).
std::string describe_run_toml(const nlohmann::json& description);

}  // namespace hvisim
