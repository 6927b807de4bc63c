// Case cranfield: the 11 mm Al 2024-T3 sphere on the 3.2 mm Al 2024-T3 plate at 500 and
// 817 m/s, against the seed paper's FE (element erosion) and DE (spot-welded discrete
// elements) results in data/validation/cranfield_cases.csv. A code-to-code comparison: the
// experiments were not found.
#include "validation/cases.hpp"
#include "validation/child_runs.hpp"
#include "validation/format.hpp"
#include "validation/model_choice.hpp"
#include "validation/reference_data.hpp"
#include "validation/run_results.hpp"
#include "validation/scenario_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <set>
#include <stdexcept>

namespace hvisim::validation {
namespace {

constexpr double kTolerance = 0.20;  // [ours], about the paper's own FE-DE spread (computed below)

// A quantity of the file that analysis.json also measures.
struct Mapping {
  std::vector<std::string> file_quantities;  // names in cranfield_cases.csv
  std::string label;
  std::string ours;                                                     // what it is read from
  std::function<std::optional<double>(const nlohmann::json&)> measure;  // SI (m, m/s) or percent
  double scale;                                                         // SI -> the file's unit
  std::string unit;
  bool judged;  // false: definitions differ too much for a verdict (info)
};

std::vector<Mapping> mappings() {
  return {
      {{"hole_radius_upper_face"},
       "hole radius, upper (impact) face",
       "bumper_hole.diameter_m / 2 (equivalent radius of the front layer's hole)",
       [](const nlohmann::json& a) -> std::optional<double> {
         const auto d = number_at(a, "bumper_hole/diameter_m");
         return d ? std::optional(*d / 2) : std::nullopt;
       },
       1e3,
       "mm",
       true},
      {{"residual_velocity"},
       "residual velocity",
       "projectile.residual_velocity_vector_m_s along the shot line (largest projectile fragment; "
       "negative: it rebounds)",
       [](const nlohmann::json& a) { return residual_velocity_along_shot_m_per_s(a); },
       1,
       "m/s",
       true},
      {{"final_projectile_height"},
       "final projectile height",
       "projectile.height_m (extent along the shot line)",
       [](const nlohmann::json& a) { return number_at(a, "projectile/height_m"); },
       1e3,
       "mm",
       true},
      {{"max_plate_displacement", "hole_edge_displacement"},
       "plate displacement at the hole edge",
       "bumper_hole.dishing_m (largest downstream displacement near the hole; the paper's is one node at "
       "the hole edge)",
       [](const nlohmann::json& a) { return number_at(a, "bumper_hole/dishing_m"); },
       1e3,
       "mm",
       true},
      {{"projectile_mass_loss"},
       "projectile mass loss",
       "1 - projectile.largest_fragment_mass_fraction (mass not in the largest projectile piece; the "
       "paper's is eroded elements)",
       [](const nlohmann::json& a) -> std::optional<double> {
         const auto f = number_at(a, "projectile/largest_fragment_mass_fraction");
         return f ? std::optional(100 * (1 - *f)) : std::nullopt;
       },
       1,
       "%",
       false},
      {{"plate_mass_loss"},
       "plate mass loss",
       "1 - bumper_hole.remaining_mass_fraction (mass not in the plate's main piece, plug included; the "
       "paper's is eroded elements)",
       [](const nlohmann::json& a) -> std::optional<double> {
         const auto f = number_at(a, "bumper_hole/remaining_mass_fraction");
         return f ? std::optional(100 * (1 - *f)) : std::nullopt;
       },
       1,
       "%",
       false},
  };
}

std::string failure_mode_of(const nlohmann::json& a) {
  const bool perforated = number_at(a, "bumper_hole/perforated").value_or(0) > 0.5;
  const double v = residual_velocity_along_shot_m_per_s(a).value_or(0);
  const double kept = number_at(a, "projectile/largest_fragment_mass_fraction").value_or(0);
  const double plate_kept = number_at(a, "bumper_hole/remaining_mass_fraction").value_or(0);
  std::string out = perforated ? "perforated" : "not perforated";
  out += fmt::format("; plate's main piece {:.0f} % of its mass", 100 * plate_kept);
  out += fmt::format("; projectile's largest piece {:.0f} %", 100 * kept);
  out += v < 0 ? fmt::format(", rebounds at {:.0f} m/s", -v) : fmt::format(", moves on at {:.0f} m/s", v);
  return out;
}

// Rounds a time up to whole 5 us.
double round_up_5us(double t_s) { return std::ceil(t_s / 5e-6) * 5e-6; }

}  // namespace

void run_cranfield_case(const ValidationContext& ctx, CaseReport& report) {
  const std::filesystem::path file = ctx.data_dir / "cranfield_cases.csv";
  const std::vector<CranfieldRow> rows = read_cranfield_cases(file);
  // Whole FCC layers give the plate's 3.2 mm within 1 %: 5 layers at 0.9 mm, 10 at 0.45 mm.
  const double spacing_m = ctx.quick ? 0.9e-3 : 0.45e-3;
  const std::vector<ModelChoice> models = compared_models(ctx.quick);

  report.description =
      "An 11 mm Al 2024-T3 sphere on a 3.2 mm Al 2024-T3 plate at 500 and 817 m/s, the case of the seed "
      "paper (Vignjevic, Campbell, Lepage, Cranfield). Its FE (element erosion) and DE (spot-welded "
      "discrete elements) results are simulations, not experiments: the experiments they compare with were "
      "not found. The default particle model has no plastic strength (its bonds are elastic to a 5 % "
      "failure strain), so at these low speeds, where strength governs, it is expected to deviate; the rows "
      "show by how much.";
  const auto case_ids = std::vector<std::string>{"CR500", "CR817"};
  struct Planned {
    std::string case_id;
    ModelChoice model;
    double speed_m_per_s, diameter_m, thickness_m, end_time_s;
  };
  std::vector<Planned> planned;
  std::vector<ChildRun> runs;
  const std::filesystem::path case_dir = ctx.case_dir(report.name);
  for (const std::string& id : case_ids) {
    const double d = cranfield_definition_si(rows, id, "projectile_diameter");
    const double t = cranfield_definition_si(rows, id, "plate_thickness");
    const double v = cranfield_definition_si(rows, id, "impact_velocity");
    const CranfieldRow* def = find_cranfield(rows, id, "case_definition", "plate_thickness");
    if (def->note.find("Al2024-T3") == std::string::npos)
      throw std::runtime_error(
          fmt::format("{}:{}: the plate material (Al2024-T3) is not in the note", file.string(), def->line));
    double v_res_min = std::numeric_limits<double>::infinity();
    for (const CranfieldRow& r : rows)
      if (r.case_id == id && r.kind == "simulation" && r.quantity == "residual_velocity" && r.value)
        v_res_min = std::min(v_res_min, *r.value);
    if (!std::isfinite(v_res_min))
      throw std::runtime_error(fmt::format("{}: no simulated residual velocity for {}", file.string(), id));
    const double end_time_s = round_up_5us((d + t) / v_res_min);
    for (const ModelChoice& m : models) {
      SphereScenario s;
      s.comment = {
          fmt::format("Cranfield case {} (data/validation/cranfield_cases.csv, "
                      "Vignjevic_Cranfield_PartI): written by hvisim validate.",
                      id)};
      s.diameter_m = d;
      s.projectile_material = "Al2024-T3";
      s.speed_m_per_s = v;
      s.plates = {{t, 4 * d, 0, "Al2024-T3"}};
      s.spacing_m = spacing_m;
      s.parameters = m.parameters;
      s.bond = m.bond;
      s.end_time_s = end_time_s;
      s.snapshot_every_s = end_time_s / 4;
      const std::string name = id + "_" + m.key;
      runs.push_back({name, write_case_scenario(case_dir, name, scenario_toml(s)), {}, !ctx.quick});
      planned.push_back({id, m, v, d, t, end_time_s});
    }
  }
  report.conditions = {
      fmt::format("geometry and speeds from {} (case_definition rows); plate width 4 D = {:.0f} mm (the file "
                  "gives none), free edges",
                  file.filename().string(), 4 * planned.front().diameter_m * 1e3),
      fmt::format("spacing r0 = {} mm: {} FCC layers through the plate, {:.0f} particles across the sphere",
                  spacing_m * 1e3, fcc_layers(planned.front().thickness_m, spacing_m),
                  planned.front().diameter_m / spacing_m),
      "end time (D + t) / v_res, v_res the lowest residual velocity of the paper's runs for that speed, "
      "rounded "
      "up to 5 us: the time for the sphere to clear the plate at that speed",
  };
  for (const Planned& p : planned)
    if (p.model.key == models.front().key)
      report.conditions.push_back(
          fmt::format("{}: {:.0f} m/s, end time {:.0f} us", p.case_id, p.speed_m_per_s, p.end_time_s * 1e6));
  for (const ModelChoice& m : models) report.conditions.push_back("model: " + m.label);

  ctx.say(fmt::format("  {} runs at r0 = {} mm", runs.size(), spacing_m * 1e3));
  const std::vector<ChildOutcome> outcomes = run_children(ctx, case_dir, runs);
  count_runs(report, outcomes);

  // The paper's own FE-DE spread, to show next to the tolerance.
  double spread = 0;
  for (const std::string& id : case_ids)
    for (const Mapping& map : mappings())
      for (const std::string& q : map.file_quantities) {
        const CranfieldRow* fe = find_cranfield(rows, id, "simulation", q, CranfieldMethod::finite_elements);
        const CranfieldRow* de =
            find_cranfield(rows, id, "simulation", q, CranfieldMethod::discrete_elements);
        if (map.judged && fe && de && fe->value && de->value && *fe->value != 0)
          spread = std::max(spread, std::abs(*de->value - *fe->value) / std::abs(*fe->value));
      }
  const std::string tolerance = fmt::format("{} [ours]", percent(kTolerance));
  report.data["runs"] = nlohmann::json::array();

  for (std::size_t k = 0; k < planned.size(); ++k) {
    const Planned& p = planned[k];
    const ChildOutcome& o = outcomes[k];
    const std::string conditions =
        fmt::format("{} ({:.0f} m/s), {}", p.case_id, p.speed_m_per_s, p.model.label);
    if (!o.finished) {
      Row row;
      row.quantity = "run";
      row.conditions = conditions;
      row.verdict = Verdict::error;
      row.note = o.failure;
      report.rows.push_back(row);
      continue;
    }
    const nlohmann::json a = read_analysis(o.dir);
    nlohmann::json jr = {
        {"case_id", p.case_id}, {"model", p.model.key}, {"quantities", nlohmann::json::array()}};
    for (const Mapping& map : mappings()) {
      const std::optional<double> ours = map.measure(a);
      for (const CranfieldMethod method :
           {CranfieldMethod::finite_elements, CranfieldMethod::discrete_elements}) {
        const CranfieldRow* ref = nullptr;
        for (const std::string& q : map.file_quantities)
          if (!ref) ref = find_cranfield(rows, p.case_id, "simulation", q, method);
        if (ref == nullptr || !ref->value) continue;
        const double sim = ours ? *ours * map.scale : std::numeric_limits<double>::quiet_NaN();
        Row row;
        row.quantity = map.label;
        row.conditions = conditions;
        row.simulated = ours ? shown(sim, 1, map.unit) : "not measured";
        row.reference = fmt::format("{} {} ({})", ref->value_text, ref->unit, to_string(method));
        row.difference = percent_difference(sim, *ref->value);
        row.tolerance = map.judged ? tolerance : "- (definitions differ)";
        row.source = fmt::format("{}, {} ({} line {})", ref->source_key, ref->method,
                                 file.filename().string(), ref->line);
        row.verdict = !map.judged ? Verdict::info
                      : ours      ? judge_relative(sim, *ref->value, kTolerance)
                                  : Verdict::fail;
        row.simulated_value = ours ? std::optional(sim) : std::nullopt;
        row.reference_value = *ref->value;
        if (!ref->note.empty()) row.note = "the paper's note: " + ref->note;
        if (map.label.starts_with("hole radius") && number_at(a, "bumper_hole/front/found").value_or(0) < 0.5)
          row.simulated = "no hole";
        report.rows.push_back(row);
        jr["quantities"].push_back({{"label", map.label},
                                    {"method", to_string(method)},
                                    {"simulated", ours ? nlohmann::json(sim) : nlohmann::json(nullptr)},
                                    {"reference", *ref->value},
                                    {"unit", map.unit}});
      }
    }
    for (const CranfieldMethod method :
         {CranfieldMethod::finite_elements, CranfieldMethod::discrete_elements}) {
      const CranfieldRow* ref = find_cranfield(rows, p.case_id, "simulation", "failure_mode", method);
      if (ref == nullptr) continue;
      Row row;
      row.quantity = "failure mode";
      row.conditions = conditions;
      row.simulated = failure_mode_of(a);
      row.reference = fmt::format("{} ({})", ref->value_text, to_string(method));
      row.difference = "-";
      row.tolerance = "-";
      row.source = fmt::format("{}, {} ({} line {})", ref->source_key, ref->method, file.filename().string(),
                               ref->line);
      row.verdict = Verdict::info;
      report.rows.push_back(row);
    }
    report.data["runs"].push_back(jr);
    for (const char* figure : {"radiograph_origin.png", "bumper_front.png"}) {
      const std::filesystem::path f = o.dir / "figures" / figure;
      std::error_code error;
      if (std::filesystem::exists(f, error)) report.figures.push_back(f);
    }
  }

  // What the file has that is not compared, and the experiments that were not found.
  std::set<std::string> compared{"failure_mode"};
  for (const Mapping& map : mappings())
    compared.insert(map.file_quantities.begin(), map.file_quantities.end());
  std::set<std::string> others;
  for (const CranfieldRow& r : rows)
    if ((r.case_id == "CR500" || r.case_id == "CR817") && r.kind == "simulation" &&
        !compared.count(r.quantity))
      others.insert(r.quantity);
  std::string other_list;
  for (const std::string& q : others) other_list += (other_list.empty() ? "" : ", ") + q;
  for (const Mapping& map : mappings()) {
    std::string names;
    for (const std::string& q : map.file_quantities) names += (names.empty() ? "" : " / ") + q;
    report.notes.push_back(fmt::format("{} ({}): ours is {}.", map.label, names, map.ours));
  }
  report.notes.push_back(fmt::format(
      "Tolerance {} [ours] for the quantities with a like-for-like definition; the paper's own FE and DE "
      "results differ from each other by up to {:.0f} % on them. Mass losses are shown without a verdict: "
      "the paper's count eroded elements, ours the mass outside the largest piece.",
      percent(kTolerance), 100 * spread));
  if (!other_list.empty())
    report.notes.push_back(
        "Not compared (analysis.json has no such quantity, or not at that time): " + other_list + ".");
  for (const CranfieldRow& r : rows)
    if (r.kind == "experiment" && r.value_text == "NOT FOUND")
      report.notes.push_back(
          fmt::format("{} {} (experiment): NOT FOUND in the data ({}).", r.case_id, r.quantity, r.note));
  report.notes.push_back(
      "CR800_semi_infinite (the paper's crater-depth calibration run) is not simulated: it needs a "
      "semi-infinite target.");
}

}  // namespace hvisim::validation
