// Case debris_speed: a thin-bumper Al-on-Al impact near 7 km/s and the debris cloud's
// leading-edge speed over the impact speed, against the literature statement of
// thresholds_and_observations.csv (TH10: debris striking the second sheet at 80-90 % of the
// projectile's speed).
#include "validation/cases.hpp"
#include "validation/child_runs.hpp"
#include "validation/format.hpp"
#include "validation/reference_data.hpp"
#include "validation/run_results.hpp"
#include "validation/scenario_text.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace hvisim::validation {
namespace {

constexpr const char* kStatementId = "TH10";
constexpr double kDiameter_m = 3.18e-3;
constexpr double kBumper_m = 0.5e-3;  // t/D = 0.157
constexpr double kSpeed_m_per_s = 7000;
constexpr double kEndTime_s = 3e-6;  // the cloud is 2-3 sphere lengths behind the bumper

}  // namespace

void run_debris_speed_case(const ValidationContext& ctx, CaseReport& report) {
  const std::filesystem::path file = ctx.data_dir / "thresholds_and_observations.csv";
  const std::vector<ThresholdRow> rows = read_thresholds(file);
  const ThresholdRow* statement = find_threshold(rows, kStatementId);
  if (statement == nullptr)
    throw std::runtime_error(fmt::format("{}: no row {}", file.string(), kStatementId));
  const std::optional<ValueRange> range = parse_value_range(statement->value_text);
  if (!range || statement->unit.find('%') == std::string::npos)
    throw std::runtime_error(fmt::format("{}:{}: {} is not a range in percent ('{}' {})", file.string(),
                                         statement->line, kStatementId, statement->value_text,
                                         statement->unit));
  const double spacing_m = ctx.quick ? 0.25e-3 : 0.1e-3;
  const double width_m = (ctx.quick ? 4 : 6) * kDiameter_m;
  report.description =
      "A 3.18 mm Al 2017-T4 sphere through a 0.5 mm Al 6061-T6 bumper (t/D = 0.16) at 7 km/s: the speed of "
      "the debris cloud's leading edge (analysis.json debris_cloud.leading_edge_velocity_over_impact_speed: "
      "the centre-of-mass speed along the shot line of the foremost significant fragment, docs/analysis.md) "
      "against the literature statement on the speed of the debris that strikes the second sheet. The "
      "leading edge is what strikes a rear wall first.";
  report.conditions = {
      fmt::format(
          "bumper width {:.1f} mm ({} d), free edges; default model (the calibrated set), brittle bonds",
          width_m * 1e3, ctx.quick ? 4 : 6),
      fmt::format("spacing r0 = {} mm: {} FCC layers through the bumper, {:.0f} particles across the sphere",
                  spacing_m * 1e3, fcc_layers(kBumper_m, spacing_m), kDiameter_m / spacing_m),
      fmt::format("measured {} us after first contact", kEndTime_s * 1e6)};
  SphereScenario s;
  s.comment = {"Debris-cloud speed case of hvisim validate (docs/validation.md)."};
  s.diameter_m = kDiameter_m;
  s.projectile_material = "Al2017-T4";
  s.speed_m_per_s = kSpeed_m_per_s;
  s.plates = {{kBumper_m, width_m, 0, "Al6061-T6"}};
  s.spacing_m = spacing_m;
  s.end_time_s = kEndTime_s;
  s.snapshot_every_s = kEndTime_s / 3;
  const std::filesystem::path case_dir = ctx.case_dir(report.name);
  const std::string name = "thin_bumper_7km_s";
  const std::vector<ChildOutcome> outcomes = run_children(
      ctx, case_dir, {{name, write_case_scenario(case_dir, name, scenario_toml(s)), {}, !ctx.quick}});
  count_runs(report, outcomes);
  if (!outcomes[0].finished) throw std::runtime_error(outcomes[0].failure);
  const nlohmann::json a = read_analysis(outcomes[0].dir);
  const auto ratio = number_at(a, "debris_cloud/leading_edge_velocity_over_impact_speed");
  const auto leading = number_at(a, "debris_cloud/leading_edge_velocity_m_s");
  const auto com_z = [&](const char* part) { return cloud_velocity_along_shot_m_per_s(a, part); };
  const std::string conditions = fmt::format("t/D = {:.2f}, V = {:g} km/s, r0 = {} mm",
                                             kBumper_m / kDiameter_m, kSpeed_m_per_s / 1e3, spacing_m * 1e3);
  const std::string source =
      fmt::format("{} ({} {}: \"{}\", {}; {})", statement->source_key, file.filename().string(),
                  statement->id, statement->quantity, statement->condition, statement->kind);
  Row row;
  row.quantity = "leading-edge speed / impact speed";
  row.conditions = conditions;
  row.simulated = ratio ? fmt::format("{:.1f} %", 100 * *ratio) : "not measured";
  row.reference = fmt::format("{} {}", statement->value_text, statement->unit);
  row.difference = "-";
  if (ratio) {
    const double v = 100 * *ratio;
    row.difference = v < range->low    ? fmt::format("{:+.1f} points below", v - range->low)
                     : v > range->high ? fmt::format("{:+.1f} points above", v - range->high)
                                       : "within";
  }
  row.tolerance = fmt::format("the stated range, {}", statement->value_text);
  row.source = source;
  row.verdict = ratio ? judge_within(100 * *ratio, range->low, range->high) : Verdict::fail;
  row.simulated_value = ratio;
  row.reference_value = (range->low + range->high) / 200;
  if (!statement->note.empty()) row.note = "the table's note: " + statement->note;
  report.rows.push_back(row);
  for (const auto& [label, value] :
       {std::pair<std::string, std::optional<double>>{"cloud centre of mass, all", com_z("all")},
        {"cloud centre of mass, projectile material", com_z("projectile")},
        {"cloud centre of mass, bumper material", com_z("bumper")}}) {
    Row r;
    r.quantity = label + " / impact speed";
    r.conditions = conditions;
    r.simulated = value ? fmt::format("{:.1f} %", 100 * *value / kSpeed_m_per_s) : "-";
    r.reference = "-";
    r.tolerance = "-";
    r.source = "shown for context";
    r.verdict = Verdict::info;
    r.simulated_value = value ? std::optional(*value / kSpeed_m_per_s) : std::nullopt;
    report.rows.push_back(r);
  }
  report.data = {{"ratio", ratio ? nlohmann::json(*ratio) : nlohmann::json(nullptr)},
                 {"leading_edge_m_s", leading ? nlohmann::json(*leading) : nlohmann::json(nullptr)},
                 {"range_low_percent", range->low},
                 {"range_high_percent", range->high},
                 {"statement", statement->id}};
  for (const char* figure : {"radiograph_origin.png", "cloud_history.png"}) {
    const std::filesystem::path f = outcomes[0].dir / "figures" / figure;
    std::error_code error;
    if (std::filesystem::exists(f, error)) report.figures.push_back(f);
  }
  report.notes.push_back(
      "The statement is about molten debris striking the second sheet of dual-sheet targets (Cour-Palais "
      "1987, "
      "citing Swift et al. 1969); the leading edge of a lattice model's cloud is its fastest coherent "
      "fragment, "
      "close to but not the same measure.");
}

}  // namespace hvisim::validation
