// Case resolution: examples/small_perforation.toml at several spacings, the bumper hole
// diameter, the projectile material's velocity in the debris cloud and its largest piece's
// residual velocity at each, and their change between spacings.
#include "validation/cases.hpp"
#include "validation/child_runs.hpp"
#include "validation/format.hpp"
#include "validation/run_results.hpp"
#include "validation/scenario_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace hvisim::validation {
namespace {

constexpr double kConvergenceTolerance = 0.10;  // [ours] change between two spacings
// A projectile whose largest piece holds less than this of its mass has shattered: that
// piece is then one fragment among many, and its speed is not a quantity that converges.
constexpr double kWholeProjectileFraction = 0.5;

std::optional<double> largest_piece_fraction(const nlohmann::json& a) {
  return number_at(a, "projectile/largest_fragment_mass_fraction");
}

struct Quantity {
  std::string label;
  std::function<std::optional<double>(const nlohmann::json&)> measure;
  double scale;
  std::string unit;
  bool of_the_largest_piece = false;  // judged only while that piece is most of the projectile
};

}  // namespace

void run_resolution_case(const ValidationContext& ctx, CaseReport& report) {
  const std::filesystem::path scenario = ctx.examples_dir / "small_perforation.toml";
  const std::vector<double> spacings_m =
      ctx.quick ? std::vector<double>{0.4e-3, 0.3e-3} : std::vector<double>{0.2e-3, 0.15e-3, 0.1e-3};
  report.description =
      "The engine's acceptance scene (a 3 mm Al 6061-T6 sphere through a 0.6 mm Al 6061-T6 plate at 5 km/s, "
      "examples/small_perforation.toml) at several spacings: the bumper hole diameter, the velocity of the "
      "projectile material's centre of mass in the debris cloud and the residual velocity of the "
      "projectile's "
      "largest piece at each, and their change from one spacing to the next. The model's parameters "
      "scale with r0 so that a lattice experiment is the same at any spacing (docs/materials.md); an impact "
      "also depends on how many particles span the plate and the sphere, which this case measures.";
  std::string list;
  for (const double s : spacings_m)
    list += (list.empty() ? "" : ", ") + fmt::format("{} mm ({} layers)", s * 1e3, fcc_layers(0.6e-3, s));
  report.conditions = {"scenario " + scenario.string() + ", only model.spacing changed", "spacings " + list,
                       fmt::format("convergence tolerance {} between consecutive spacings [ours]",
                                   percent(kConvergenceTolerance))};
  // The finest (and by far the dearest) run starts first, so that the others run beside it.
  std::vector<ChildRun> runs;
  for (auto s = spacings_m.rbegin(); s != spacings_m.rend(); ++s)
    runs.push_back(
        {fmt::format("r0={:g}mm", *s * 1e3), scenario, {fmt::format("model.spacing={}", *s)}, !ctx.quick});
  const std::filesystem::path case_dir = ctx.case_dir(report.name);
  std::vector<ChildOutcome> outcomes = run_children(ctx, case_dir, runs);
  std::reverse(outcomes.begin(), outcomes.end());  // coarse to fine, as spacings_m
  count_runs(report, outcomes);

  const std::vector<Quantity> quantities{
      {"bumper hole diameter", [](const nlohmann::json& a) { return number_at(a, "bumper_hole/diameter_m"); },
       1e3, "mm"},
      {"projectile material's velocity in the cloud",
       [](const nlohmann::json& a) { return cloud_velocity_along_shot_m_per_s(a, "projectile"); }, 1, "m/s"},
      {"residual velocity of the largest piece",
       [](const nlohmann::json& a) { return residual_velocity_along_shot_m_per_s(a); }, 1, "m/s", true},
      {"largest projectile piece", largest_piece_fraction, 100, "% of its mass"}};
  // The convergence rows: every quantity but the piece's mass fraction itself.
  const std::size_t judged_quantities = quantities.size() - 1;
  std::vector<std::vector<std::optional<double>>> values(quantities.size());
  report.data["spacings_m"] = spacings_m;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    std::optional<nlohmann::json> a;
    if (outcomes[k].finished) a = read_analysis(outcomes[k].dir);
    for (std::size_t q = 0; q < quantities.size(); ++q) {
      const std::optional<double> v = a ? quantities[q].measure(*a) : std::nullopt;
      values[q].push_back(v);
      Row row;
      row.quantity = quantities[q].label;
      row.conditions = fmt::format("r0 = {:g} mm", spacings_m[k] * 1e3);
      row.simulated = v ? shown(*v, quantities[q].scale, quantities[q].unit) : "no result";
      row.reference = "-";
      row.difference = "-";
      row.tolerance = "-";
      row.source = "this case's own runs";
      row.verdict = v ? Verdict::info : Verdict::error;
      if (!outcomes[k].finished) row.note = outcomes[k].failure;
      row.simulated_value = v;
      report.rows.push_back(row);
    }
    if (outcomes[k].finished) {
      const std::filesystem::path f = outcomes[k].dir / "figures" / "bumper_front.png";
      std::error_code error;
      if (std::filesystem::exists(f, error)) report.figures.push_back(f);
    }
  }
  const std::vector<std::optional<double>>& piece_fraction = values.back();
  for (std::size_t q = 0; q < quantities.size(); ++q) {
    nlohmann::json series = nlohmann::json::array();
    for (const auto& v : values[q]) series.push_back(v ? nlohmann::json(*v) : nlohmann::json(nullptr));
    report.data[quantities[q].label] = series;
    if (q >= judged_quantities) continue;
    for (std::size_t k = 1; k < spacings_m.size(); ++k) {
      const auto& coarse = values[q][k - 1];
      const auto& fine = values[q][k];
      Row row;
      row.quantity = quantities[q].label + ", change";
      row.conditions = fmt::format("r0 {:g} -> {:g} mm", spacings_m[k - 1] * 1e3, spacings_m[k] * 1e3);
      row.tolerance = percent(kConvergenceTolerance) + " [ours]";
      row.source = "this case's own runs";
      if (coarse && fine) {
        row.simulated = shown(*fine, quantities[q].scale, quantities[q].unit);
        row.reference = shown(*coarse, quantities[q].scale, quantities[q].unit) + " (coarser)";
        row.difference = percent_difference(*fine, *coarse);
        row.verdict = judge_relative(*fine, *coarse, kConvergenceTolerance);
        row.simulated_value = *fine;
        row.reference_value = *coarse;
        const double whole = std::min(piece_fraction[k - 1].value_or(0.0), piece_fraction[k].value_or(0.0));
        if (quantities[q].of_the_largest_piece && whole < kWholeProjectileFraction) {
          row.verdict = Verdict::info;
          row.tolerance = "- (the projectile shattered)";
          row.note = fmt::format(
              "the largest piece holds {:.1f} % and {:.1f} % of the projectile: one fragment among many, "
              "whose "
              "speed does not converge; the projectile material's velocity in the cloud is judged instead",
              100 * piece_fraction[k - 1].value_or(0.0), 100 * piece_fraction[k].value_or(0.0));
        }
      } else {
        row.simulated = "no result";
        row.verdict = Verdict::error;
      }
      report.rows.push_back(row);
    }
  }
  if (ctx.quick)
    report.notes.push_back(
        "Quick set: two coarse spacings (2 and 3 layers through the plate); the full set runs 0.2, 0.15 and "
        "0.1 mm.");
}

}  // namespace hvisim::validation
