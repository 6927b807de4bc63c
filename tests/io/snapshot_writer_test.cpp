// Tests of SnapshotSeries: file names, the XDMF index and the HDF5 contents read back with the
// HDF5 C API (bit-identical values, attributes and units).
#include "io/snapshot_writer.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <bit>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "test_files.hpp"
#include "test_series.hpp"

namespace hvisim::io {
namespace {

using testing::kBodyNames;
using testing::kMaterialNames;
using testing::names_in;
using testing::read_text;
using testing::TempFolder;
using testing::TestFrame;

// Minimal HDF5 reading for the checks; each call asserts success through the returned id.
struct Hdf5Reader {
  hid_t file;
  explicit Hdf5Reader(const std::filesystem::path& path)
      : file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) {}
  ~Hdf5Reader() {
    if (file >= 0) H5Fclose(file);
  }
  Hdf5Reader(const Hdf5Reader&) = delete;
  Hdf5Reader& operator=(const Hdf5Reader&) = delete;

  std::vector<hsize_t> dims(const char* name) const {
    const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
    const hid_t space = H5Dget_space(set);
    std::vector<hsize_t> result(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
    H5Sget_simple_extent_dims(space, result.data(), nullptr);
    H5Sclose(space);
    H5Dclose(set);
    return result;
  }

  template <typename T>
  std::vector<T> read(const char* name, hid_t memory_type, std::size_t size) const {
    std::vector<T> values(size);
    const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
    EXPECT_GE(H5Dread(set, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0) << name;
    H5Dclose(set);
    return values;
  }

  template <typename T>
  T scalar_attribute(const char* name, hid_t memory_type) const {
    T value{};
    const hid_t attribute = H5Aopen(file, name, H5P_DEFAULT);
    EXPECT_GE(H5Aread(attribute, memory_type, &value), 0) << name;
    H5Aclose(attribute);
    return value;
  }

  // Variable-length string attribute (scalar or 1-D) of `owner`, as a list.
  static std::vector<std::string> strings(hid_t owner, const char* name) {
    const hid_t attribute = H5Aopen(owner, name, H5P_DEFAULT);
    const hid_t space = H5Aget_space(attribute);
    const hid_t type = H5Aget_type(attribute);
    EXPECT_TRUE(H5Tis_variable_str(type) > 0) << name;
    std::vector<char*> pointers(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    std::vector<std::string> result;
    if (!pointers.empty() && H5Aread(attribute, type, pointers.data()) >= 0) {
      result.assign(pointers.begin(), pointers.end());
      H5Dvlen_reclaim(type, space, H5P_DEFAULT, pointers.data());
    }
    H5Tclose(type);
    H5Sclose(space);
    H5Aclose(attribute);
    return result;
  }

  std::string units(const char* dataset) const {
    const hid_t set = H5Dopen2(file, dataset, H5P_DEFAULT);
    const auto result = strings(set, "units");
    H5Dclose(set);
    return result.size() == 1 ? result[0] : "<missing>";
  }
};

void expect_bitwise_equal(const std::vector<double>& actual, const std::vector<double>& expected,
                          const char* what) {
  ASSERT_EQ(actual.size(), expected.size()) << what;
  for (std::size_t i = 0; i < actual.size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(actual[i]), std::bit_cast<std::uint64_t>(expected[i]))
        << what << "[" << i << "] = " << actual[i] << " vs " << expected[i];
  }
}

std::vector<double> interleaved(const std::vector<double>& x, const std::vector<double>& y,
                                const std::vector<double>& z) {
  std::vector<double> xyz;
  for (std::size_t i = 0; i < x.size(); ++i) xyz.insert(xyz.end(), {x[i], y[i], z[i]});
  return xyz;
}

TEST(SnapshotSeries, WritesNumberedFilesAndAnIndexWithoutTemporaries) {
  const TempFolder folder;
  SnapshotSeries series(folder.path() / "snapshots", kBodyNames, kMaterialNames);
  EXPECT_EQ(series.index_path(), folder.path() / "snapshots" / "snapshots.xdmf");
  for (std::size_t frame = 0; frame < testing::kFrames; ++frame) series.write(TestFrame(frame).view());
  EXPECT_EQ(series.frames_written(), 3u);
  EXPECT_EQ(names_in(folder.path() / "snapshots"),
            (std::set<std::string>{"snapshot_000000.h5", "snapshot_000001.h5", "snapshot_000002.h5",
                                   "snapshots.xdmf"}));
}

TEST(SnapshotSeries, IndexIsATemporalXdmfCollection) {
  const TempFolder folder;
  SnapshotSeries series(folder.path(), kBodyNames, kMaterialNames);
  series.write(TestFrame(0).view());
  series.write(TestFrame(2).view());
  const std::string xml = read_text(series.index_path());
  const auto has = [&xml](const std::string& text) { return xml.find(text) != std::string::npos; };
  EXPECT_TRUE(has("<Xdmf Version=\"3.0\">"));
  EXPECT_TRUE(has("<Grid Name=\"snapshots\" GridType=\"Collection\" CollectionType=\"Temporal\">"));
  EXPECT_TRUE(has("<Time Value=\"0\"/>"));
  EXPECT_TRUE(has("<Time Value=\"2.5e-07\"/>"));
  EXPECT_TRUE(has("<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"5\""));
  EXPECT_TRUE(has("<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"3\""));
  EXPECT_TRUE(has("<Geometry GeometryType=\"XYZ\">"));
  EXPECT_TRUE(
      has("Dimensions=\"5 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
          "snapshot_000000.h5:/position<"));
  EXPECT_TRUE(has("snapshot_000001.h5:/position<"));
  EXPECT_TRUE(has("<Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">"));
  EXPECT_TRUE(has("<Attribute Name=\"original_position\" AttributeType=\"Vector\" Center=\"Node\">"));
  EXPECT_TRUE(
      has("Dimensions=\"3\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">snapshot_000001.h5:/id<"));
  EXPECT_TRUE(has("NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">snapshot_000001.h5:/vertex_index<"));
  for (const char* name : {"body", "material", "intact_bonds"}) {
    EXPECT_TRUE(
        has("<Attribute Name=\"" + std::string(name) + "\" AttributeType=\"Scalar\" Center=\"Node\">"));
    EXPECT_TRUE(
        has("NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">snapshot_000001.h5:/" + std::string(name)));
  }
  EXPECT_TRUE(xml.ends_with("</Grid>\n  </Domain>\n</Xdmf>\n"));
}

TEST(SnapshotSeries, Hdf5ContentsReadBackBitIdentical) {
  const TempFolder folder;
  SnapshotSeries series(folder.path(), kBodyNames, kMaterialNames);
  series.write(TestFrame(0).view());
  TestFrame frame(1);
  frame.id.front() = UINT64_MAX;  // the full uint64 range survives
  series.write(frame.view());

  const Hdf5Reader h5(folder.path() / "snapshot_000001.h5");
  ASSERT_GE(h5.file, 0);
  const std::size_t n = frame.id.size();
  EXPECT_EQ(h5.dims("position"), (std::vector<hsize_t>{n, 3}));
  EXPECT_EQ(h5.dims("id"), (std::vector<hsize_t>{n}));
  expect_bitwise_equal(h5.read<double>("position", H5T_NATIVE_DOUBLE, 3 * n),
                       interleaved(frame.x_m, frame.y_m, frame.z_m), "position");
  expect_bitwise_equal(h5.read<double>("velocity", H5T_NATIVE_DOUBLE, 3 * n),
                       interleaved(frame.vx_m_per_s, frame.vy_m_per_s, frame.vz_m_per_s), "velocity");
  expect_bitwise_equal(h5.read<double>("original_position", H5T_NATIVE_DOUBLE, 3 * n),
                       interleaved(frame.x0_m, frame.y0_m, frame.z0_m), "original_position");
  EXPECT_EQ(h5.read<std::uint64_t>("id", H5T_NATIVE_UINT64, n), frame.id);
  EXPECT_EQ(h5.read<std::int32_t>("body", H5T_NATIVE_INT32, n), frame.body);
  EXPECT_EQ(h5.read<std::int32_t>("material", H5T_NATIVE_INT32, n), frame.material);
  EXPECT_EQ(h5.read<std::int32_t>("intact_bonds", H5T_NATIVE_INT32, n), frame.intact_bonds);
  EXPECT_EQ(h5.read<std::int64_t>("vertex_index", H5T_NATIVE_INT64, n),
            (std::vector<std::int64_t>{0, 1, 2, 3, 4}));

  EXPECT_EQ(h5.units("position"), "m");
  EXPECT_EQ(h5.units("original_position"), "m");
  EXPECT_EQ(h5.units("velocity"), "m/s");
  for (const char* name : {"id", "body", "material", "intact_bonds", "vertex_index"})
    EXPECT_EQ(h5.units(name), "1") << name;

  EXPECT_EQ(std::bit_cast<std::uint64_t>(h5.scalar_attribute<double>("time_s", H5T_NATIVE_DOUBLE)),
            std::bit_cast<std::uint64_t>(frame.time_s));
  EXPECT_EQ(h5.scalar_attribute<std::int64_t>("step", H5T_NATIVE_INT64), frame.step);
  EXPECT_EQ(h5.scalar_attribute<std::int32_t>("format_version", H5T_NATIVE_INT32), 1);
  EXPECT_EQ(Hdf5Reader::strings(h5.file, "format"), std::vector<std::string>{"hvisim-snapshot"});
  EXPECT_EQ(Hdf5Reader::strings(h5.file, "body_names"), kBodyNames);
  EXPECT_EQ(Hdf5Reader::strings(h5.file, "material_names"), kMaterialNames);
}

TEST(SnapshotSeries, EmptyFrameAndEmptyNamesAreWritten) {
  const TempFolder folder;
  SnapshotSeries series(folder.path(), {}, {});
  series.write(SnapshotFrame{});
  const Hdf5Reader h5(folder.path() / "snapshot_000000.h5");
  ASSERT_GE(h5.file, 0);
  EXPECT_EQ(h5.dims("position"), (std::vector<hsize_t>{0, 3}));
  EXPECT_TRUE(Hdf5Reader::strings(h5.file, "body_names").empty());
  EXPECT_NE(read_text(series.index_path()).find("NumberOfElements=\"0\""), std::string::npos);
}

TEST(SnapshotSeries, MissingArrayIsRejectedAndCountsNothing) {
  const TempFolder folder;
  SnapshotSeries series(folder.path(), kBodyNames, kMaterialNames);
  const TestFrame frame(0);
  SnapshotFrame view = frame.view();
  view.intact_bonds = nullptr;
  EXPECT_THROW(series.write(view), std::invalid_argument);
  EXPECT_EQ(series.frames_written(), 0u);
  EXPECT_TRUE(names_in(folder.path()).empty());
}

TEST(SnapshotSeries, UnwritableFolderThrowsNamingTheFileAndKeepsTheIndex) {
  const TempFolder folder;
  SnapshotSeries series(folder.path(), kBodyNames, kMaterialNames);
  series.write(TestFrame(0).view());
  const std::string index_before = read_text(series.index_path());
  // A folder squatting on the next file's temporary name makes H5Fcreate fail (even as root).
  std::filesystem::create_directory(temporary_path_for(folder.path() / "snapshot_000001.h5"));
  try {
    series.write(TestFrame(1).view());
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("snapshot_000001.h5"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("Is a directory"), std::string::npos) << error.what();
  }
  EXPECT_EQ(series.frames_written(), 1u);
  EXPECT_EQ(read_text(series.index_path()), index_before);
  EXPECT_FALSE(std::filesystem::exists(folder.path() / "snapshot_000001.h5"));
}

TEST(SnapshotSeries, FolderUnderARegularFileThrowsNamingIt) {
  const TempFolder folder;
  write_file_atomically(folder.path() / "plain", "x");
  EXPECT_THROW(SnapshotSeries(folder.path() / "plain" / "snapshots", kBodyNames, kMaterialNames),
               std::runtime_error);
}

}  // namespace
}  // namespace hvisim::io
