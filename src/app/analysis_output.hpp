// Analysis of a run folder: every snapshot for the time series (cloud.csv), one of them in full
// (analysis.json, fragments.csv), then the pictures (figures/*.png). Used at the end of
// `hvisim run` and by `hvisim analyze`. Quantities are defined in docs/analysis.md.
#pragma once

#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "analysis/impact_analysis.hpp"
#include "analysis/scene.hpp"

namespace hvisim {

struct RunAnalysisOptions {
  std::optional<double> time_s;  // analyse the snapshot nearest this time in full (default: the last)
  analysis::AnalysisOptions analysis;
  bool figures = true;  // run scripts/figures/make_figures.py
  bool quiet = false;   // no messages on stderr
};

// The analysis.json document of one analysed snapshot (keys in docs/analysis.md).
nlohmann::json analysis_json(const analysis::ImpactAnalysis& a, const analysis::Scene& scene,
                             const io::Snapshot& s);

// fragments.csv: one row per fragment, by decreasing mass, with the cumulative counts.
std::string fragments_csv(const analysis::ImpactAnalysis& a, const std::vector<std::string>& body_names);

// Reads RUN_DIR/scenario.resolved.toml, RUN_DIR/snapshots/snapshot_*.h5 and RUN_DIR/energy.csv;
// writes RUN_DIR/analysis.json, fragments.csv, cloud.csv and figures/. Returns analysis.json's
// document. Throws std::runtime_error when the folder has no snapshot or no resolved scenario;
// a failure of the pictures is only reported.
nlohmann::json analyze_run_directory(const std::filesystem::path& run_dir, const RunAnalysisOptions& options);

}  // namespace hvisim
