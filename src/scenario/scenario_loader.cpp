// Loading a scenario: read the file, parse the TOML, apply overrides, validate, and report all errors.
#include "scenario/scenario_loader.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "scenario/diagnostics.hpp"
#include "scenario/scenario_document.hpp"
#include "scenario/scenario_overrides.hpp"
#include "scenario/toml_guard.hpp"

namespace hvisim {
namespace {

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) {
    if (!out.empty()) out += '\n';
    out += line;
  }
  return out;
}

// runs/<stem of the scenario file>.
std::filesystem::path default_output_dir(const std::string& source_name) {
  const std::filesystem::path stem = std::filesystem::path(source_name).stem();
  return std::filesystem::path("runs") / (stem.empty() ? std::filesystem::path("scenario") : stem);
}

std::string read_whole_file(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::exists(file, error))
    throw ScenarioError({fmt::format("{}: scenario file not found", file.string())});
  if (std::filesystem::is_directory(file, error))
    throw ScenarioError({fmt::format("{}: is a folder, not a scenario file", file.string())});
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw ScenarioError(
        {fmt::format("{}: cannot open scenario file: {}", file.string(), std::strerror(errno))});
  // Stops reading just past the limit, so that /dev/zero or a huge file is refused, not read.
  std::string text;
  char chunk[65536];
  while (text.size() <= kMaxScenarioBytes && in.read(chunk, sizeof chunk).gcount() > 0)
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw ScenarioError({fmt::format("{}: cannot read scenario file", file.string())});
  if (text.size() > kMaxScenarioBytes)
    throw ScenarioError(
        {fmt::format("{}: larger than {} MiB: not a scenario file", file.string(), kMaxScenarioBytes >> 20)});
  return text;
}

}  // namespace

ScenarioError::ScenarioError(std::vector<std::string> error_messages)
    : std::runtime_error(join_lines(error_messages)), messages(std::move(error_messages)) {}

Scenario load_scenario_string(std::string_view toml_text, const std::string& source_name,
                              const std::vector<std::string>& overrides,
                              const std::filesystem::path& base_dir) {
  Diagnostics diagnostics(source_name);
  if (const auto problem = toml_nesting_problem(toml_text)) {
    const toml::source_position where{static_cast<toml::source_index>(problem->line),
                                      static_cast<toml::source_index>(problem->column)};
    diagnostics.error_at("", toml::source_region{where, where, nullptr}, problem->message);
    throw ScenarioError(diagnostics.messages());
  }
  toml::table root;
  try {
    root = toml::parse(toml_text, std::string_view(source_name));
  } catch (const toml::parse_error& error) {
    diagnostics.error_at("", error.source(), fmt::format("TOML syntax error: {}", error.description()));
    throw ScenarioError(diagnostics.messages());
  }
  apply_overrides(root, overrides, diagnostics);
  Scenario scenario = read_scenario(root, default_output_dir(source_name), base_dir, diagnostics);
  if (diagnostics.has_errors()) throw ScenarioError(diagnostics.messages());
  return scenario;
}

Scenario load_scenario_file(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  Scenario scenario =
      load_scenario_string(read_whole_file(file), file.string(), overrides, file.parent_path());
  scenario.source_file = file;
  return scenario;
}

}  // namespace hvisim
