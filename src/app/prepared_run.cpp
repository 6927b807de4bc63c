#include "app/prepared_run.hpp"

#include "scenario/scenario_loader.hpp"

namespace hvisim {

PreparedRun prepare_run(const std::filesystem::path& scenario_file,
                        const std::vector<std::string>& overrides) {
  PreparedRun p;
  p.scenario = load_scenario_file(scenario_file, overrides);
  p.system = build_system(p.scenario);
  p.plan = plan_run(p.scenario, p.system);
  return p;
}

}  // namespace hvisim
