// `hvisim analyze`: analyse a run folder and print the headline numbers.
#include "app/analyze_command.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "app/analysis_output.hpp"
#include "app/commands.hpp"

namespace hvisim {

int analyze_command(const AnalyzeOptions& options) {
  if (!std::filesystem::exists(options.run_dir / "scenario.resolved.toml")) {
    fmt::print(stderr, "error: {} is not a run folder (no scenario.resolved.toml)\n",
               options.run_dir.string());
    return kExitBadInput;
  }
  RunAnalysisOptions run_options;
  run_options.time_s = options.time_s;
  run_options.analysis.proximity_factor = options.proximity_factor;
  run_options.figures = options.figures;
  run_options.quiet = options.quiet;
  try {
    const nlohmann::json a = analyze_run_directory(options.run_dir, run_options);
    if (!options.quiet) {
      const auto number = [](const nlohmann::json& j) { return j.is_number() ? j.get<double>() : 0.0; };
      fmt::print(
          "t = {:.4g} us: {} fragments, largest {:.3g} mg; projectile: largest piece {:.1f} % at {:.4g} "
          "m/s{}\n",
          number(a["time_s"]) * 1e6, a["fragments"]["count"].get<std::size_t>(),
          number(a["fragments"]["largest_mass_kg"]) * 1e6,
          100 * number(a["projectile"]["largest_fragment_mass_fraction"]),
          number(a["projectile"]["residual_velocity_m_s"]),
          a["projectile"]["fragmented"].get<bool>() ? " (fragmented)" : "");
      fmt::print("bumper hole {:.3g} mm (front), {:.3g} mm (rear); debris cloud front at {:.4g} m/s\n",
                 number(a["bumper_hole"]["diameter_m"]) * 1e3,
                 number(a["bumper_hole"]["rear_diameter_m"]) * 1e3,
                 number(a["debris_cloud"]["leading_edge_velocity_m_s"]));
      for (const auto& wall : a["rear_walls"])
        fmt::print("rear wall {}: {}{}\n", wall["index"].get<int>(),
                   wall["perforated"].get<bool>() ? "perforated" : "not perforated",
                   wall["detached_spall"].get<bool>() ? ", detached spall" : "");
    }
    return kExitOk;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: the analysis failed: {}\n", e.what());
    return kExitRunFailed;
  }
}

}  // namespace hvisim
