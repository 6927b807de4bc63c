// Case whipple_dev: the development Whipple tests (data/validation/whipple_dev_tests.csv), one
// run each, with the rear-wall verdict of docs/whipple.md against the observed outcome, next to
// what the JSC Whipple equation predicts for the same tests.
#include "empirical/jsc_whipple.hpp"
#include "empirical/whipple_tests.hpp"
#include "validation/cases.hpp"
#include "validation/child_runs.hpp"
#include "validation/format.hpp"
#include "validation/run_results.hpp"
#include "validation/whipple_scenario.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace hvisim::validation {
namespace {

// The quick set: Swift 1968 shots 2068 (NP) and 2067 (P), the same sphere, speed and bumper,
// a 1.27 mm and a 0.79 mm rear wall.
constexpr int kQuickRows[] = {192, 205};

std::vector<empirical::WhippleTest> quick_selection(const std::vector<empirical::WhippleTest>& all) {
  std::vector<empirical::WhippleTest> out;
  for (const int row : kQuickRows)
    for (const auto& t : all)
      if (t.row == row) out.push_back(t);
  if (out.size() == 2) return out;
  out.clear();  // another table: its first NP and first P test
  for (const bool perforated : {false, true})
    for (const auto& t : all)
      if (t.perforated == perforated) {
        out.push_back(t);
        break;
      }
  return out;
}

const char* pnp(bool perforated) { return perforated ? "P" : "NP"; }

std::string fraction_text(int right, int n) {
  return n > 0 ? fmt::format("{}/{} ({:.0f} %)", right, n, 100.0 * right / n) : "0/0";
}

}  // namespace

void run_whipple_case(const ValidationContext& ctx, CaseReport& report) {
  const std::filesystem::path file = ctx.data_dir / "whipple_dev_tests.csv";
  const std::vector<empirical::WhippleTest> all = empirical::read_whipple_tests(file);
  const std::vector<empirical::WhippleTest> tests = ctx.quick ? quick_selection(all) : all;
  const WhippleSpacing& spacing = whipple_spacing_named(ctx.whipple_spacing);
  const WhippleRules rules = ctx.quick ? kQuickWhippleRules : spacing.rules;
  const bool full_spacing = !ctx.quick && spacing.name == "full";
  report.description =
      "One run per development Whipple test (Swift et al. 1968 and Lundeberg et al., as compiled in "
      "pyBLOSSUM): the rear wall fails (P) when it is perforated or sheds detached spall (docs/whipple.md), "
      "the JSC equation's criterion. The fraction of tests where hvisim gets P/NP right is shown next to "
      "the JSC Whipple equation's on the same tests. These tests were chosen near the ballistic limit, and "
      "they are the development slice: they judge the workflow, not the model.";
  report.conditions = {
      fmt::format("{} of the {} tests in {}", tests.size(), all.size(), file.filename().string()),
      "materials: AA2017-T4 -> Al2017-T4, AA6061-T6 -> Al6061-T6, AA2024-T3 -> Al2024-T3, AA99.9% (pure "
      "aluminium) -> Al1100-O, the closest built-in; default model (the calibrated sets), brittle bonds",
      "bumper width 6 d; rear wall 2 (S tan 30 deg + 2 d), the footprint of a 30 deg cloud plus two "
      "diameters, "
      "capped at " +
          fmt::format("{:g} d", rules.wall_cap_over_d),
      "end time S / (0.4 V) + 5 us (the bulk of the cloud moves at about 0.4 V)",
      fmt::format(
          "spacing r0 = min(d / {0:g}, t_min sqrt2 / {1:g}): {0:g} particles across the sphere, at "
          "least {2} FCC layers in the thinner plate, then the largest spacing at or below it where the "
          "lattice sphere is within 1 % of its nominal mass (docs/model.md section 1){3}",
          rules.particles_across, rules.layer_spacings, static_cast<int>(std::ceil(rules.layer_spacings)),
          ctx.quick      ? std::string("; a check of the workflow")
          : full_spacing ? std::string()
                         : fmt::format("; the {} spacing", spacing.name)),
      "JSC: NASA/TM-2009-214785 Eqs. 4-23 to 4-26 with the table's own densities, yield and thicknesses "
      "(docs/empirical.md)"};

  const std::filesystem::path case_dir = ctx.case_dir(report.name);
  std::vector<ChildRun> runs;
  std::vector<double> spacings;
  for (const auto& t : tests) {
    const SphereScenario s = whipple_scenario(t, rules);
    const std::string name = fmt::format("row{:04d}_shot{}", t.row, t.shot_id);
    runs.push_back({name, write_case_scenario(case_dir, name, scenario_toml(s)), {}, false});
    spacings.push_back(s.spacing_m);
  }
  ctx.say(fmt::format("  {} tests", runs.size()));
  const std::vector<ChildOutcome> outcomes = run_children(ctx, case_dir, runs);
  count_runs(report, outcomes);

  Table table{"Per test (d projectile diameter, V speed, tb bumper, S gap, tw rear wall)",
              {"row", "shot", "d (mm)", "V (km/s)", "tb (mm)", "S (mm)", "tw (mm)", "r0 (mm), layers tb/tw",
               "observed", "hvisim", "JSC (dc mm)"},
              {}};
  std::vector<empirical::WhippleTest> scored;
  int hvisim_right = 0;
  int hvisim_conservative = 0, hvisim_non_conservative = 0;
  report.data["tests"] = nlohmann::json::array();
  for (std::size_t k = 0; k < tests.size(); ++k) {
    const auto& t = tests[k];
    const auto limit = empirical::jsc_whipple_ballistic_limit(t.config);
    const bool jsc_p = t.projectile_diameter_m >= limit.dc_m;
    std::optional<bool> ours;
    std::string failure = outcomes[k].failure;
    if (outcomes[k].finished) {
      try {
        ours = rear_wall_failed(read_analysis(outcomes[k].dir));
        if (!ours) failure = "analysis.json has no rear wall";
      } catch (const std::exception& e) {
        failure = e.what();
      }
    }
    const std::string conditions = fmt::format(
        "d {:.3g} mm, V {:.3g} km/s, tb {:.3g} mm, S {:.3g} mm, tw {:.3g} mm; r0 {:.3g} mm",
        t.projectile_diameter_m * 1e3, t.config.speed_m_per_s / 1e3, t.config.bumper_thickness_m * 1e3,
        t.config.gap_m * 1e3, t.config.wall_thickness_m * 1e3, spacings[k] * 1e3);
    Row row;
    row.quantity = fmt::format("rear wall, row {} (shot {})", t.row, t.shot_id);
    row.conditions = conditions;
    row.reference = std::string(pnp(t.perforated)) + " (observed)";
    row.tolerance = "same outcome";
    row.source = fmt::format("{} ({} row {})", t.source_key, file.filename().string(), t.row);
    if (ours) {
      row.simulated = pnp(*ours);
      row.difference = *ours == t.perforated ? "agrees" : "differs";
      row.verdict = judge_outcome(*ours, t.perforated);
      hvisim_right += *ours == t.perforated ? 1 : 0;
      hvisim_conservative += *ours && !t.perforated ? 1 : 0;
      hvisim_non_conservative += !*ours && t.perforated ? 1 : 0;
      scored.push_back(t);
    } else {
      row.simulated = "no result";
      row.verdict = Verdict::error;
      row.note = failure;
    }
    row.note +=
        (row.note.empty() ? "" : "; ") + fmt::format("JSC: {} (dc {:.3g} mm)", pnp(jsc_p), limit.dc_m * 1e3);
    report.rows.push_back(row);
    table.rows.push_back(
        {std::to_string(t.row), t.shot_id, fmt::format("{:.3g}", t.projectile_diameter_m * 1e3),
         fmt::format("{:.3g}", t.config.speed_m_per_s / 1e3),
         fmt::format("{:.3g}", t.config.bumper_thickness_m * 1e3),
         fmt::format("{:.3g}", t.config.gap_m * 1e3), fmt::format("{:.3g}", t.config.wall_thickness_m * 1e3),
         fmt::format("{:.3g} ({}/{})", spacings[k] * 1e3,
                     fcc_layers(t.config.bumper_thickness_m, spacings[k]),
                     fcc_layers(t.config.wall_thickness_m, spacings[k])),
         pnp(t.perforated), ours ? pnp(*ours) : "-",
         fmt::format("{} ({:.3g})", pnp(jsc_p), limit.dc_m * 1e3)});
    report.data["tests"].push_back({{"row", t.row},
                                    {"observed", t.perforated},
                                    {"hvisim", ours ? nlohmann::json(*ours) : nlohmann::json(nullptr)},
                                    {"jsc", jsc_p},
                                    {"tb_over_d", t.config.bumper_thickness_m / t.projectile_diameter_m},
                                    {"tw_over_d", t.config.wall_thickness_m / t.projectile_diameter_m},
                                    {"speed_m_s", t.config.speed_m_per_s}});
  }
  report.tables.push_back(table);

  const empirical::WhippleScore jsc = empirical::score_jsc_whipple(scored);
  const int n = static_cast<int>(scored.size());
  Row total;
  total.quantity = "fraction of P/NP right";
  total.conditions = fmt::format("the {} tests that ran", n);
  total.simulated = "hvisim " + fraction_text(hvisim_right, n);
  total.reference = "JSC equation " + fraction_text(jsc.correct, jsc.tests);
  total.difference = fmt::format("{:+d} tests", hvisim_right - jsc.correct);
  total.tolerance = "-";
  total.source = "observed outcomes of " + file.filename().string() + "; JSC: NASA/TM-2009-214785";
  total.verdict = Verdict::info;
  total.simulated_value = n > 0 ? std::optional(static_cast<double>(hvisim_right) / n) : std::nullopt;
  total.reference_value = jsc.tests > 0 ? std::optional(jsc.correct_fraction()) : std::nullopt;
  report.rows.push_back(total);
  Row misses = total;
  misses.quantity = "misses: non-conservative / conservative";
  misses.simulated = fmt::format("hvisim {} / {}", hvisim_non_conservative, hvisim_conservative);
  misses.reference = fmt::format("JSC equation {} / {}", jsc.non_conservative, jsc.conservative);
  misses.difference = "-";
  misses.simulated_value = misses.reference_value = std::nullopt;
  misses.note = "non-conservative: predicted NP, observed P; conservative: predicted P, observed NP";
  report.rows.push_back(misses);
  report.data["hvisim_right"] = hvisim_right;
  report.data["jsc_right"] = jsc.correct;
  report.data["scored"] = n;
  if (!ctx.quick && !full_spacing)
    report.notes.push_back(fmt::format(
        "The {0} spacing (--whipple-spacing {0}): {1}, against 10 particles and 3 layers for the full "
        "spacing. A verdict near the ballistic limit can change with the spacing: quote the full spacing.",
        spacing.name, spacing.description));
  if (ctx.quick)
    report.notes.push_back(
        "Quick set: two tests at 4.5 particles across the sphere, and 2-3 layers through the plates; the "
        "verdicts check the workflow, not the model.");
  report.notes.push_back(
      "The whole set is the development slice of the test database (near the ballistic limit by design): "
      "use it to build and tune the workflow, and judge the model on other tests.");
}

}  // namespace hvisim::validation
