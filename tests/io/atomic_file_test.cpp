// Tests of write_file_atomically / temporary_path_for / commit_temporary.
#include "io/atomic_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <set>
#include <stdexcept>
#include <string>

#include "test_files.hpp"

namespace hvisim::io {
namespace {

using testing::names_in;
using testing::read_text;
using testing::TempFolder;

TEST(AtomicFile, TemporaryIsAHiddenSiblingNamedWithThePid) {
  EXPECT_EQ(temporary_path_for("/a/b/out.xdmf"),
            std::filesystem::path("/a/b/.out.xdmf.tmp." + std::to_string(::getpid())));
}

TEST(AtomicFile, CreatesTheFileWithTheContentAndNoTemporary) {
  const TempFolder folder;
  const auto path = folder.path() / "out.txt";
  write_file_atomically(path, std::string("line 1\n\0binary", 14));
  EXPECT_EQ(read_text(path), std::string("line 1\n\0binary", 14));
  EXPECT_EQ(names_in(folder.path()), std::set<std::string>{"out.txt"});
}

TEST(AtomicFile, ReplacesAnEarlierFile) {
  const TempFolder folder;
  const auto path = folder.path() / "out.txt";
  write_file_atomically(path, "a much longer first version\n");
  write_file_atomically(path, "second\n");
  EXPECT_EQ(read_text(path), "second\n");
  EXPECT_EQ(names_in(folder.path()), std::set<std::string>{"out.txt"});
}

TEST(AtomicFile, ThrowsNamingThePathWhenTheFolderIsARegularFile) {
  const TempFolder folder;
  write_file_atomically(folder.path() / "plain", "not a folder");
  const auto path = folder.path() / "plain" / "out.txt";
  try {
    write_file_atomically(path, "x");
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("Not a directory"), std::string::npos) << error.what();
  }
  EXPECT_EQ(read_text(folder.path() / "plain"), "not a folder");
}

TEST(AtomicFile, FailedWriteLeavesTheEarlierFileUntouched) {
  const TempFolder folder;
  const auto path = folder.path() / "out.txt";
  write_file_atomically(path, "old\n");
  // A folder squatting on the temporary name makes the write fail (even as root).
  std::filesystem::create_directory(temporary_path_for(path));
  EXPECT_THROW(write_file_atomically(path, "new\n"), std::runtime_error);
  EXPECT_EQ(read_text(path), "old\n");
}

TEST(AtomicFile, FailedCommitRemovesTheTemporaryAndKeepsTheTarget) {
  const TempFolder folder;
  const auto target = folder.path() / "target";
  std::filesystem::create_directories(target / "occupied");  // rename() of a file onto a folder fails
  const auto temporary = temporary_path_for(target);
  write_file_atomically(folder.path() / "content", "data");
  std::filesystem::rename(folder.path() / "content", temporary);
  try {
    commit_temporary(temporary, target);
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(target.string()), std::string::npos) << error.what();
  }
  EXPECT_FALSE(std::filesystem::exists(temporary));
  EXPECT_TRUE(std::filesystem::is_directory(target / "occupied"));
}

TEST(AtomicFile, CommitMovesTheTemporaryIntoPlace) {
  const TempFolder folder;
  const auto target = folder.path() / "target.h5";
  const auto temporary = temporary_path_for(target);
  write_file_atomically(folder.path() / "content", "payload");
  std::filesystem::rename(folder.path() / "content", temporary);
  commit_temporary(temporary, target);
  EXPECT_EQ(read_text(target), "payload");
  EXPECT_EQ(names_in(folder.path()), std::set<std::string>{"target.h5"});
}

}  // namespace
}  // namespace hvisim::io
