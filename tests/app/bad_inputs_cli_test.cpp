// Every bad scenario in tests/bad_inputs/ through the executable: `hvisim run FILE -o DIR` must exit with
// code 2 (not a signal), within a time limit, print the file's "# expect: " text on stderr, and start no
// run: no output folder, no "hvisim run ... ->" banner. Plus inputs that cannot carry an expect line.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kBadInputsDir = fs::path(HVISIM_SOURCE_DIR) / "tests/bad_inputs";
constexpr auto kTimeLimit = std::chrono::seconds(60);

struct Outcome {
  bool exited = false;  // false: killed by a signal, or by us after kTimeLimit
  int code = -1;        // exit code, or the signal number
  std::string err;      // stderr
};

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs hvisim with args, stdout and stderr to files in work; kills it after kTimeLimit.
Outcome run_hvisim(const std::vector<std::string>& args, const fs::path& work) {
  const fs::path out_file = work / "stdout.txt", err_file = work / "stderr.txt";
  const pid_t child = ::fork();
  if (child == 0) {
    const int out = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, 1);
    ::dup2(err, 2);
    std::vector<char*> argv{const_cast<char*>(HVISIM_BINARY)};
    for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);
    ::execv(HVISIM_BINARY, argv.data());
    ::_exit(127);
  }
  Outcome outcome;
  if (child < 0) return outcome;
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + kTimeLimit;
  while (::waitpid(child, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(child, SIGKILL);
      ::waitpid(child, &status, 0);
      outcome.err = "(killed after the time limit)\n";
      return outcome;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  outcome.exited = WIFEXITED(status);
  outcome.code = outcome.exited ? WEXITSTATUS(status) : WTERMSIG(status);
  outcome.err = slurp(err_file);
  return outcome;
}

// A fresh folder for one test, removed at the end.
class WorkFolder {
 public:
  WorkFolder() {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    std::replace(name.begin(), name.end(), '/', '_');
    path_ = fs::temp_directory_path() / ("hvisim_badcli_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~WorkFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// Runs `hvisim run scenario -o WORK/out` and checks the common promises; returns stderr.
std::string expect_refused(const fs::path& scenario, const WorkFolder& work) {
  const fs::path out = work.path() / "out";
  const Outcome r = run_hvisim({"run", scenario.string(), "-o", out.string()}, work.path());
  EXPECT_TRUE(r.exited) << "killed (signal " << r.code << "):\n" << r.err;
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(fs::exists(out)) << "an output folder was created";
  EXPECT_EQ(r.err.find(" -> "), std::string::npos) << "a run started:\n" << r.err;
  return r.err;
}

std::vector<std::string> bad_input_names() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(kBadInputsDir))
    if (entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string expected_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string first_line;
  std::getline(in, first_line);
  const std::string marker = "# expect: ";
  return first_line.starts_with(marker) ? first_line.substr(marker.size()) : std::string();
}

class CliBadInput : public testing::TestWithParam<std::string> {};

TEST_P(CliBadInput, ExitsWithTwoAndTheExpectedMessageAndStartsNoRun) {
  const WorkFolder work;
  const fs::path file = kBadInputsDir / (GetParam() + ".toml");
  const std::string expected = expected_text(file);
  ASSERT_FALSE(expected.empty()) << file << " has no '# expect: ' first line";
  const std::string err = expect_refused(file, work);
  EXPECT_NE(err.find(expected), std::string::npos) << "expected: " << expected << "\ngot:\n" << err;
}

INSTANTIATE_TEST_SUITE_P(File, CliBadInput, testing::ValuesIn(bad_input_names()),
                         [](const testing::TestParamInfo<std::string>& param_info) {
                           return param_info.param;
                         });

TEST(CliBadInputFiles, ThereAreAtLeastThirty) { EXPECT_GE(bad_input_names().size(), 30u); }

TEST(CliBadInputFiles, EmptyFile) {
  const WorkFolder work;
  std::ofstream(work.path() / "empty.toml").flush();
  EXPECT_NE(expect_refused(work.path() / "empty.toml", work).find("missing section [projectile]"),
            std::string::npos);
}

TEST(CliBadInputFiles, BinaryGarbageWithoutAHeader) {
  const WorkFolder work;
  std::string bytes;
  for (int i = 0; i < 4096; ++i) bytes += static_cast<char>((i * 167 + 13) % 256);
  std::ofstream(work.path() / "garbage.toml", std::ios::binary) << bytes;
  EXPECT_NE(expect_refused(work.path() / "garbage.toml", work).find("TOML syntax error"), std::string::npos);
}

TEST(CliBadInputFiles, EndlessDeviceIsRefusedNotRead) {
  if (!fs::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero";
  const WorkFolder work;
  EXPECT_NE(expect_refused("/dev/zero", work).find("not a scenario file"), std::string::npos);
}

TEST(CliBadInputFiles, MissingFileAndFolder) {
  const WorkFolder work;
  EXPECT_NE(expect_refused(work.path() / "missing.toml", work).find("scenario file not found"),
            std::string::npos);
  EXPECT_NE(expect_refused(kBadInputsDir, work).find("is a folder"), std::string::npos);
}

TEST(CliBadInputFiles, BadOverrideOnAGoodFile) {
  const WorkFolder work;
  const fs::path good = fs::path(HVISIM_SOURCE_DIR) / "examples/small_perforation.toml";
  const fs::path out = work.path() / "out";
  const Outcome r =
      run_hvisim({"run", good.string(), "-o", out.string(), "--set", "projectile.speed=5 mm"}, work.path());
  EXPECT_TRUE(r.exited && r.code == 2) << r.code << "\n" << r.err;
  EXPECT_NE(r.err.find("--set projectile.speed=5 mm"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));

  const Outcome bytes = run_hvisim(
      {"run", good.string(), "-o", out.string(), "--set", "output.dir=runs/\xFF\xFE"}, work.path());
  EXPECT_TRUE(bytes.exited && bytes.code == 2) << bytes.code << "\n" << bytes.err;
  EXPECT_NE(bytes.err.find("is not valid UTF-8 text"), std::string::npos) << bytes.err;
  EXPECT_FALSE(fs::exists(out));
}

// A valid scenario with an output folder that cannot be used: exit code 2 before the run starts, and
// earlier results untouched. Enable (drop DISABLED_) once `hvisim run` calls io::ensure_writable_output_dir.
TEST(CliOutputFolder, UnusableOutputFolderIsBadInputBeforeTheRunStarts) {
  const WorkFolder work;
  const fs::path scenario = work.path() / "tiny.toml";
  std::ofstream(scenario)
      << "[projectile]\ndiameter = \"1.6 mm\"\nmaterial = \"Al2017-T4\"\nspeed = \"4 km/s\"\n"
         "[[plate]]\nthickness = \"0.4 mm\"\nwidth = \"4 mm\"\nmaterial = \"Al6061-T6\"\n"
         "[model]\nspacing = \"0.2 mm\"\n[run]\nend_time = \"0.05 us\"\n";
  const fs::path earlier = work.path() / "earlier_results.json";
  std::ofstream(earlier) << "{\"earlier\": true}\n";
  for (const fs::path& out : {fs::path("/proc/forbidden"), earlier / "run", earlier}) {
    const Outcome r = run_hvisim({"run", scenario.string(), "-q", "-o", out.string()}, work.path());
    EXPECT_TRUE(r.exited && r.code == 2) << out << ": " << r.code << "\n" << r.err;
    EXPECT_NE(r.err.find("cannot use output folder"), std::string::npos) << out << ":\n" << r.err;
    EXPECT_EQ(r.err.find(" -> "), std::string::npos) << "a run started:\n" << r.err;
  }
  EXPECT_EQ(slurp(earlier), "{\"earlier\": true}\n");
}

}  // namespace
