// libFuzzer target for the scenario loader: arbitrary bytes must give a Scenario or a ScenarioError,
// never a crash, a sanitizer report or any other exception.
//
// Each input is tried twice: (1) as a whole TOML file; (2) split at its first newline, the first line as a
// --set override applied to the rest. A scenario that loads must load again from its resolved TOML.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "scenario/scenario_loader.hpp"

namespace {

[[noreturn]] void fail(const char* what, std::string_view detail) {
  std::fprintf(stderr, "scenario_fuzzer: %s: %.*s\n", what, static_cast<int>(detail.size()), detail.data());
  std::abort();
}

// Loads text; returns whether it gave a Scenario. Only ScenarioError may come out of the loader.
bool load(std::string_view text, const std::vector<std::string>& overrides) {
  hvisim::Scenario scenario;
  try {
    scenario = hvisim::load_scenario_string(text, "fuzz.toml", overrides, "/tmp/hvisim_fuzz");
  } catch (const hvisim::ScenarioError&) {
    return false;
  } catch (const std::exception& error) {
    fail("an exception other than ScenarioError escaped", error.what());
  }
  const std::string resolved = hvisim::resolved_scenario_toml(scenario);
  try {
    hvisim::load_scenario_string(resolved, "fuzz.resolved.toml", {}, "/tmp/hvisim_fuzz");
  } catch (const std::exception& error) {
    fail("the resolved scenario does not load again", error.what());
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  load(input, {});
  const std::size_t newline = input.find('\n');
  if (newline != std::string_view::npos)
    load(input.substr(newline + 1), {std::string(input.substr(0, newline))});
  return 0;
}
