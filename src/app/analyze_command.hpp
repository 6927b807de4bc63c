// `hvisim analyze RUN_DIR [--time T] [--proximity F]`: re-runs the analysis of a finished run.
#pragma once

#include <filesystem>
#include <optional>

namespace hvisim {

struct AnalyzeOptions {
  std::filesystem::path run_dir;
  std::optional<double> time_s;   // analyse the snapshot nearest this time (default: the last)
  double proximity_factor = 0.0;  // > 0: touching particles (closer than F r0) join a fragment
  bool figures = true;
  bool quiet = false;
};

// Exit codes as the other subcommands: 0 done, 2 not a run folder, 3 the analysis failed.
int analyze_command(const AnalyzeOptions& options);

}  // namespace hvisim
