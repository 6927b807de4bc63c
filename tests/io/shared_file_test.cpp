// Tests of io/shared_file.hpp on one process: RowRuns from rows, and a dataset written
// by runs of rows lands at those rows (what each rank of a distributed run does in its
// share of a shared file), the rows nobody writes keeping HDF5's fill value (0).
#include "io/shared_file.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/hdf5_file.hpp"
#include "test_files.hpp"

namespace hvisim::io {
namespace {

using testing::TempFolder;

TEST(RowRuns, MergesConsecutiveRowsIntoRuns) {
  const RowRuns r = RowRuns::of_rows({1, 2, 3, 7, 9, 10}, 12);
  EXPECT_EQ(r.total, 12u);
  ASSERT_EQ(r.runs.size(), 3u);
  EXPECT_EQ(r.runs[0], (std::array<std::uint64_t, 2>{1, 3}));
  EXPECT_EQ(r.runs[1], (std::array<std::uint64_t, 2>{7, 1}));
  EXPECT_EQ(r.runs[2], (std::array<std::uint64_t, 2>{9, 2}));
  EXPECT_EQ(r.count(), 6u);
  EXPECT_EQ(RowRuns::of_rows({}, 4).count(), 0u);
  EXPECT_EQ(RowRuns::all(5).runs.size(), 1u);
  EXPECT_TRUE(RowRuns::none(5).runs.empty());
  EXPECT_TRUE(RowRuns::block(3, 0, 5).runs.empty());
}

TEST(RowRuns, RejectsRowsOutOfOrderOrBeyondTheTotal) {
  EXPECT_THROW(RowRuns::of_rows({2, 1}, 4), std::invalid_argument);
  EXPECT_THROW(RowRuns::of_rows({1, 1}, 4), std::invalid_argument);
  EXPECT_THROW(RowRuns::of_rows({4}, 4), std::invalid_argument);
  EXPECT_THROW(RowRuns::block(3, 2, 4), std::invalid_argument);
}

TEST(SharedFile, RowsLandWhereTheRunsSay) {
  TempFolder folder;
  const auto path = folder.path() / "rows.h5";
  const RowRuns rows = RowRuns::of_rows({1, 2, 4}, 6);
  const std::vector<double> xyz{1, 2, 3, 4, 5, 6, 7, 8, 9};  // rows 1, 2 and 4, packed
  const std::vector<std::int32_t> body{11, 12, 14};
  {
    Hdf5File f = Hdf5File::create(path, FileSharing{});
    f.write_rows("position", xyz.data(), rows, 3, "m");
    f.write_rows("body", body.data(), rows, 0, "1");
    f.write_rows("nothing_here", body.data(), RowRuns::none(3), 0, "1");
    f.close();
  }
  const Hdf5File f = Hdf5File::open_read_only(path);
  EXPECT_EQ(f.read<double>("position", 3),
            (std::vector<double>{0, 0, 0, 1, 2, 3, 4, 5, 6, 0, 0, 0, 7, 8, 9, 0, 0, 0}));
  EXPECT_EQ(f.read<std::int32_t>("body", 0), (std::vector<std::int32_t>{0, 11, 12, 0, 14, 0}));
  EXPECT_EQ(f.read<std::int32_t>("nothing_here", 0), (std::vector<std::int32_t>{0, 0, 0}));
}

TEST(SharedFile, AProcessThatDoesNotCommitLeavesTheHeaderDataToTheCommitter) {
  TempFolder folder;
  const auto path = folder.path() / "header.h5";
  FileSharing other;
  other.commits = false;
  const std::vector<double> times{0.5, 1.5};
  {
    Hdf5File f = Hdf5File::create(path, other);
    f.write("snapshot_times", times.data(), times.size(), 0, "s");
    f.close();
  }
  EXPECT_EQ(Hdf5File::open_read_only(path).read<double>("snapshot_times", 0), (std::vector<double>{0, 0}));
}

TEST(SharedFile, TheTemporaryNameIsTheCommittersWhenShared) {
  FileSharing alone;
  EXPECT_EQ(alone.temporary_for("/run/a.h5"), temporary_path_for("/run/a.h5"));
  FileSharing group;
  group.committer_pid = 4242;
  group.wait_for_all = [] {};
  EXPECT_EQ(group.temporary_for("/run/a.h5"), std::filesystem::path("/run/.a.h5.tmp.4242"));
}

}  // namespace
}  // namespace hvisim::io
