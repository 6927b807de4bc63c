// `hvisim check SCENARIO [--json]`: validate and describe a run without running it.
#include "app/commands.hpp"
#include "app/prepared_run.hpp"
#include "app/run_report.hpp"
#include "scenario/scenario_loader.hpp"

#include <fmt/format.h>

namespace hvisim {

int check_command(const CheckOptions& options) {
  try {
    const PreparedRun p = prepare_run(options.scenario, options.overrides);
    const nlohmann::json d = describe_run(p.scenario, p.system, p.plan);
    if (options.json)
      fmt::print("{}\n", d.dump(2));
    else
      fmt::print("{}: OK\n{}", options.scenario.string(), describe_run_text(d));
    return kExitOk;
  } catch (const ScenarioError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {  // std::bad_alloc from build_system: a scene too large for memory
    fmt::print(stderr, "error: cannot prepare the run: {}\n", e.what());
    return kExitRunFailed;
  }
}

}  // namespace hvisim
