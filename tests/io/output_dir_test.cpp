// ensure_writable_output_dir: clear errors for unusable folders, nothing left behind, earlier files kept.
#include "io/output_dir.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "test_files.hpp"

namespace hvisim::io {
namespace {

namespace fs = std::filesystem;
using testing::names_in;
using testing::read_text;
using testing::TempFolder;

// The message of the OutputDirError that ensure_writable_output_dir throws, or "" if it throws none.
std::string error_of(const fs::path& dir, std::uintmax_t required_bytes = 0) {
  try {
    ensure_writable_output_dir(dir, required_bytes);
  } catch (const OutputDirError& error) {
    return error.what();
  }
  return {};
}

TEST(OutputDir, CreatesAMissingFolderChainAndLeavesNoProbe) {
  const TempFolder temp;
  const fs::path dir = temp.path() / "a" / "b" / "run";
  EXPECT_EQ(error_of(dir), "");
  EXPECT_TRUE(fs::is_directory(dir));
  EXPECT_TRUE(names_in(dir).empty());
}

TEST(OutputDir, KeepsTheFilesOfAnEarlierRun) {
  const TempFolder temp;
  std::ofstream(temp.path() / "summary.json") << "{\"earlier\": true}\n";
  EXPECT_EQ(error_of(temp.path()), "");
  EXPECT_EQ(names_in(temp.path()), std::set<std::string>{"summary.json"});
  EXPECT_EQ(read_text(temp.path() / "summary.json"), "{\"earlier\": true}\n");
}

TEST(OutputDir, AFolderUnderARegularFileIsRefusedAndNamesTheFile) {
  const TempFolder temp;
  const fs::path file = temp.path() / "results.txt";
  std::ofstream(file) << "earlier results\n";
  const std::string error = error_of(file / "sub" / "run");
  EXPECT_NE(error.find(file.string() + " is a file, not a folder"), std::string::npos) << error;
  EXPECT_EQ(read_text(file), "earlier results\n");
}

TEST(OutputDir, AnExistingFileIsNotAFolder) {
  const TempFolder temp;
  std::ofstream(temp.path() / "out") << "x";
  EXPECT_NE(error_of(temp.path() / "out").find("it exists and is not a folder"), std::string::npos);
  if (fs::exists("/dev/full")) {
    EXPECT_NE(error_of("/dev/full").find("/dev/full: it exists and is not a folder"), std::string::npos);
  }
}

TEST(OutputDir, AFolderThatCannotBeCreatedIsRefused) {
  if (!fs::is_directory("/proc/self")) GTEST_SKIP() << "no /proc";
  const std::string error = error_of("/proc/forbidden/run");
  EXPECT_NE(error.find("cannot use output folder /proc/forbidden/run: cannot create /proc/forbidden"),
            std::string::npos)
      << error;
  EXPECT_FALSE(fs::exists("/proc/forbidden"));
}

TEST(OutputDir, AReadOnlyFolderIsRefusedAndWhatWasCreatedIsRemoved) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders";
  const TempFolder temp;
  const fs::path read_only = temp.path() / "ro";
  fs::create_directory(read_only);
  fs::permissions(read_only, fs::perms::owner_read | fs::perms::owner_exec);
  EXPECT_NE(error_of(read_only / "run").find("Permission denied"), std::string::npos);
  EXPECT_NE(error_of(read_only).find("cannot create a file in it"), std::string::npos);
  fs::permissions(read_only, fs::perms::owner_all);
}

// A file system that refuses data: RLIMIT_FSIZE makes write() fail (EFBIG), as a full disk would (ENOSPC).
TEST(OutputDir, AFolderWhereFilesCannotBeWrittenIsRefusedAndRemoved) {
  const TempFolder temp;
  const fs::path dir = temp.path() / "new" / "run";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{16, 16};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    const std::string error = error_of(dir);
    const bool ok = error.find("cannot write a file in it: File too large") != std::string::npos &&
                    !fs::exists(temp.path() / "new");
    ::_exit(ok ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
}

TEST(OutputDir, NotEnoughFreeSpaceIsRefused) {
  const TempFolder temp;
  const std::string error = error_of(temp.path() / "run", std::uintmax_t{1} << 62);
  EXPECT_NE(error.find("MiB are free there"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(temp.path() / "run"));
}

}  // namespace
}  // namespace hvisim::io
