// hvisim: command-line entry point. Parses arguments and hands over to a subcommand.
#include "app/commands.hpp"

#include <fmt/format.h>
#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
  using namespace hvisim;
  CLI::App app{"hvisim: discrete-element simulation of hypervelocity impact (Watson-Steinhauser model)"};
  app.set_version_flag("--version", std::string("hvisim ") + HVISIM_VERSION);
  app.require_subcommand(1);

  RunOptions run;
  std::string run_output;
  CLI::App* run_cmd = app.add_subcommand("run", "Simulate a scenario and write its outputs");
  run_cmd->add_option("scenario", run.scenario, "Scenario file (TOML)")->required();
  run_cmd->add_option("-o,--output", run_output, "Output folder (default: the scenario's output.dir)");
  run_cmd->add_option("-j,--threads", run.threads, "OpenMP threads (default: run.threads, then all cores)")
      ->check(CLI::NonNegativeNumber);
  run_cmd->add_option("--set", run.overrides, "Override a scenario value: key.path=value (repeatable)");
  run_cmd->add_flag("-q,--quiet", run.quiet, "No progress display");

  CheckOptions check;
  CLI::App* check_cmd = app.add_subcommand("check", "Validate a scenario and print what the run would be");
  check_cmd->add_option("scenario", check.scenario, "Scenario file (TOML)")->required();
  check_cmd->add_option("--set", check.overrides, "Override a scenario value: key.path=value (repeatable)");
  check_cmd->add_flag("--json", check.json, "Print JSON instead of text");

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }
  if (!run_output.empty()) run.output_dir = run_output;
  if (*run_cmd) return run_command(run);
  if (*check_cmd) return check_command(check);
  return kExitBadInput;
}
