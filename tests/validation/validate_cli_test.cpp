// hvisim validate end to end, through the executable: the quick set writes report.md,
// report.html and report.json with every case and none errored; a second command over the same
// folder reuses the finished runs; a stopped one exits with 128 + the signal and the same command
// resumes its runs; an unknown case is refused with the list of cases.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const char* const kCases[] = {"hugoniot",    "spall",        "cranfield", "single_wall",
                              "whipple_dev", "debris_speed", "resolution"};

struct Result {
  int exit_code = -1;
  std::string output;
  double wall_s = 0;
};

Result run_hvisim(const std::string& args) {
  const auto start = std::chrono::steady_clock::now();
  const std::string cmd = std::string(HVISIM_BINARY) + " " + args + " 2>&1";
  Result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) r.output += buffer;
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("hvisim_validate_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  return dir;
}

// Starts hvisim with args, reads its output (stdout and stderr), and sends `signal` `delay_s`
// seconds after `trigger` has appeared.
Result run_and_signal(const std::vector<std::string>& args, const std::string& trigger, double delay_s,
                      int signal) {
  int fds[2];
  if (pipe(fds) != 0) return {};
  std::vector<std::string> text{HVISIM_BINARY};
  text.insert(text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    close(fds[0]);
    close(fds[1]);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(fds[1]);
  Result r;
  bool sent = false;
  char buffer[4096];
  ssize_t n;
  while ((n = read(fds[0], buffer, sizeof buffer)) > 0) {
    r.output.append(buffer, static_cast<std::size_t>(n));
    if (!sent && r.output.find(trigger) != std::string::npos) {
      usleep(static_cast<useconds_t>(delay_s * 1e6));
      kill(pid, signal);
      sent = true;
    }
  }
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

bool python_plots() {
  return std::system("/usr/bin/python3 -c 'import matplotlib, h5py, numpy' 2>/dev/null") == 0;
}

TEST(Validate, AnUnknownCaseIsRefusedWithTheListOfCases) {
  const fs::path dir = fresh_dir("bad");
  const Result r = run_hvisim("validate --quick --only hugoniot,nosuch -o " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown case 'nosuch'"), std::string::npos) << r.output;
  for (const char* c : kCases) EXPECT_NE(r.output.find(c), std::string::npos) << c;
  EXPECT_FALSE(fs::exists(dir / "report.md"));
}

TEST(Validate, TheWhippleSpacingIsFullCoarseOrRoughAndBelongsToTheFullSet) {
  const fs::path dir = fresh_dir("spacing");
  const Result both =
      run_hvisim("validate --quick --whipple-spacing coarse --only whipple_dev -o " + dir.string());
  EXPECT_EQ(both.exit_code, 2) << both.output;
  EXPECT_NE(both.output.find("--whipple-spacing coarse applies to the full set"), std::string::npos)
      << both.output;
  const Result unknown =
      run_hvisim("validate --whipple-spacing medium --only whipple_dev -o " + dir.string());
  EXPECT_NE(unknown.exit_code, 0) << unknown.output;
  EXPECT_NE(unknown.output.find("medium"), std::string::npos) << unknown.output;
  EXPECT_NE(unknown.output.find("rough"), std::string::npos) << unknown.output;  // the allowed ones are named
  EXPECT_FALSE(fs::exists(dir / "report.md"));
}

TEST(Validate, TheRoughSpacingPlansEveryWhippleTestAtTheQuickRules) {
  const fs::path dir = fresh_dir("rough_plan");
  const Result r =
      run_hvisim("validate --only whipple_dev --whipple-spacing rough --plan -o " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("--whipple-spacing rough"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("46 tests"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("cannot be prepared"), std::string::npos) << r.output;
  // Row 192 (3.18 mm sphere, 1.6 and 1.27 mm plates): the rule's d / 4.5 makes the lattice sphere
  // 17 % heavy, so the spacing is the finer one that gives it its nominal mass, d / 4.7304.
  const std::string scenario = read_file(dir / "runs" / "whipple_dev" / "row0192_shot2068.toml");
  const std::size_t at = scenario.find("\nspacing = ");
  ASSERT_NE(at, std::string::npos) << scenario;
  EXPECT_NEAR(3.18e-3 / std::stod(scenario.substr(at + 11)), 4.7304, 1e-3) << scenario;
  EXPECT_FALSE(fs::exists(dir / "report.md"));
}

TEST(Validate, QuickSetWritesTheReportWithEveryCaseAndNoneErrored) {
  const fs::path dir = fresh_dir("quick");
  const Result r = run_hvisim("validate --quick -j 2 -q -o " + dir.string());
  std::fprintf(stderr, "hvisim validate --quick -j 2: %.0f s\n", r.wall_s);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"report.md", "report.html", "report.json"}) ASSERT_TRUE(fs::exists(dir / f)) << f;

  const nlohmann::json report = nlohmann::json::parse(read_file(dir / "report.json"));
  EXPECT_EQ(report["header"]["quick"], true);
  EXPECT_NE(report["header"]["command_line"].get<std::string>().find("validate --quick"), std::string::npos);
  EXPECT_FALSE(report["header"]["commit"].get<std::string>().empty());
  ASSERT_EQ(report["cases"].size(), std::size(kCases));
  const std::string md = read_file(dir / "report.md");
  const std::string html = read_file(dir / "report.html");
  for (std::size_t k = 0; k < std::size(kCases); ++k) {
    const auto& c = report["cases"][k];
    EXPECT_EQ(c["name"], kCases[k]);
    EXPECT_NE(c["verdict"], "error") << kCases[k] << ": " << c["error"];
    EXPECT_FALSE(c["rows"].empty()) << kCases[k];
    for (const auto& row : c["rows"]) {
      EXPECT_NE(row["verdict"], "error") << kCases[k] << ": " << row["quantity"] << " " << row["note"];
      EXPECT_FALSE(row["source"].get<std::string>().empty()) << kCases[k] << ": " << row["quantity"];
    }
    EXPECT_NE(md.find(std::string("## ") + kCases[k] + ":"), std::string::npos) << kCases[k];
    EXPECT_NE(html.find(std::string("id=\"") + kCases[k] + "\""), std::string::npos) << kCases[k];
  }
  // The reference values come from the data files, with their source keys.
  EXPECT_NE(md.find("Vignjevic_Cranfield_PartI"), std::string::npos);
  EXPECT_NE(md.find("CourPalais1987_IJIE5"), std::string::npos);
  EXPECT_NE(md.find("Swift1968_AFML68257"), std::string::npos);
  EXPECT_NE(md.find("Steinberg1996_via_Uintah"), std::string::npos);
  if (python_plots()) {
    EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
    EXPECT_TRUE(fs::exists(dir / "figures" / "hugoniot.png"));
  }

  // The same folder again: the finished runs are reused, nothing is simulated.
  const Result again = run_hvisim("validate --quick -j 2 --only resolution,debris_speed -o " + dir.string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(again.output.find("  run "), std::string::npos) << again.output;
  const nlohmann::json second = nlohmann::json::parse(read_file(dir / "report.json"));
  ASSERT_EQ(second["cases"].size(), 2u);
  EXPECT_EQ(second["cases"][0]["name"], "debris_speed");
  EXPECT_EQ(second["cases"][1]["name"], "resolution");
  EXPECT_LT(again.wall_s, 30.0) << again.output;
  fs::remove_all(dir);
}

TEST(Validate, AStoppedReportExitsWith128PlusTheSignalAndTheSameCommandContinues) {
  const fs::path dir = fresh_dir("stop");
  const std::vector<std::string> args{"validate", "--quick", "--only", "cranfield",
                                      "-j",       "2",       "-o",     dir.string()};
  const Result stopped = run_and_signal(args, "  run CR817_default", 1.0, SIGTERM);
  ASSERT_EQ(stopped.exit_code, 128 + SIGTERM) << stopped.output;
  const nlohmann::json report = nlohmann::json::parse(read_file(dir / "report.json"));
  ASSERT_EQ(report["cases"].size(), 1u);
  EXPECT_EQ(report["cases"][0]["verdict"], "error");
  EXPECT_NE(report["cases"][0]["error"].get<std::string>().find("signal 15"), std::string::npos);
  // The runs that were cut short left a checkpoint, and the same command resumes them.
  const Result again = run_hvisim("validate --quick --only cranfield -j 2 -o " + dir.string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("(resumed)"), std::string::npos) << again.output;
  const nlohmann::json done = nlohmann::json::parse(read_file(dir / "report.json"));
  EXPECT_NE(done["cases"][0]["verdict"], "error") << done["cases"][0]["error"];
  fs::remove_all(dir);
}

}  // namespace
