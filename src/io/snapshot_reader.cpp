// read_snapshot: the HDF5 C API counterpart of SnapshotSeries::write.
#include "io/snapshot_reader.hpp"

#include "io/hdf5_file.hpp"
#include "io/xyz_columns.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string_view>
#include <utility>

namespace hvisim::io {
namespace {

class SnapshotFileReader {
 public:
  explicit SnapshotFileReader(const std::filesystem::path& path)
      : path_(path), file_(check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open"), H5Fclose) {}

  bool has(const char* name) const { return H5Lexists(file_.get(), name, H5P_DEFAULT) > 0; }
  bool has_attribute(const char* name) const { return H5Aexists(file_.get(), name) > 0; }

  // Reads a 1-D dataset or a rows x columns one, flattened row by row; `rows` receives dims[0].
  template <typename T>
  std::vector<T> dataset(const char* name, hid_t memory_type, std::size_t columns, std::size_t& rows) const {
    Hdf5Id set(check(H5Dopen2(file_.get(), name, H5P_DEFAULT), name), H5Dclose);
    Hdf5Id space(check(H5Dget_space(set.get()), name), H5Sclose);
    std::array<hsize_t, 2> dims{0, 0};
    const int rank = check(H5Sget_simple_extent_ndims(space.get()), name);
    if (rank != (columns == 0 ? 1 : 2)) fail(name, "unexpected rank");
    check(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr), name);
    if (columns != 0 && dims[1] != columns) fail(name, "unexpected number of columns");
    rows = static_cast<std::size_t>(dims[0]);
    std::vector<T> values(rows * std::max<std::size_t>(columns, 1));
    if (!values.empty())
      check(H5Dread(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), name);
    return values;
  }

  template <typename T>
  T scalar_attribute(const char* name, hid_t memory_type) const {
    Hdf5Id attribute(check(H5Aopen(file_.get(), name, H5P_DEFAULT), name), H5Aclose);
    T value{};
    check(H5Aread(attribute.get(), memory_type, &value), name);
    return value;
  }

  std::vector<double> double_array_attribute(const char* name) const {
    Hdf5Id attribute(check(H5Aopen(file_.get(), name, H5P_DEFAULT), name), H5Aclose);
    Hdf5Id space(check(H5Aget_space(attribute.get()), name), H5Sclose);
    const hssize_t n = check(H5Sget_simple_extent_npoints(space.get()), name);
    std::vector<double> values(static_cast<std::size_t>(n));
    if (n > 0) check(H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, values.data()), name);
    return values;
  }

  std::vector<std::string> string_array_attribute(const char* name) const {
    Hdf5Id attribute(check(H5Aopen(file_.get(), name, H5P_DEFAULT), name), H5Aclose);
    Hdf5Id space(check(H5Aget_space(attribute.get()), name), H5Sclose);
    Hdf5Id type(check(H5Aget_type(attribute.get()), name), H5Tclose);
    const hssize_t n = check(H5Sget_simple_extent_npoints(space.get()), name);
    std::vector<std::string> out;
    if (n <= 0) return out;
    std::vector<char*> pointers(static_cast<std::size_t>(n), nullptr);
    check(H5Aread(attribute.get(), type.get(), pointers.data()), name);
    for (char* p : pointers) out.emplace_back(p != nullptr ? p : "");
    H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, pointers.data());
    return out;
  }

  template <typename R>
  R check(R result, std::string_view what) const {
    if (result < 0) fail(what, "HDF5 call failed");
    return result;
  }
  [[noreturn]] void fail(std::string_view what, std::string_view why) const {
    throw std::runtime_error(fmt::format("cannot read snapshot {}: '{}': {}", path_.string(), what, why));
  }

 private:
  std::filesystem::path path_;
  Hdf5Id file_;
};

}  // namespace

Snapshot read_snapshot(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path))
    throw std::runtime_error(fmt::format("cannot read snapshot {}: no such file", path.string()));
  SnapshotFileReader file(path);
  Snapshot s;
  std::size_t n = 0, rows = 0;
  s.id = file.dataset<std::uint64_t>("id", H5T_NATIVE_UINT64, 0, n);
  const auto require_rows = [&](const char* name) {
    if (rows != n) file.fail(name, fmt::format("{} rows, expected {}", rows, n));
  };
  split_xyz(file.dataset<double>("position", H5T_NATIVE_DOUBLE, 3, rows), s.x_m, s.y_m, s.z_m);
  require_rows("position");
  split_xyz(file.dataset<double>("velocity", H5T_NATIVE_DOUBLE, 3, rows), s.vx_m_per_s, s.vy_m_per_s,
            s.vz_m_per_s);
  require_rows("velocity");
  split_xyz(file.dataset<double>("original_position", H5T_NATIVE_DOUBLE, 3, rows), s.x0_m, s.y0_m, s.z0_m);
  require_rows("original_position");
  s.body = file.dataset<std::int32_t>("body", H5T_NATIVE_INT32, 0, rows);
  require_rows("body");
  s.material = file.dataset<std::int32_t>("material", H5T_NATIVE_INT32, 0, rows);
  require_rows("material");
  s.intact_bonds = file.dataset<std::int32_t>("intact_bonds", H5T_NATIVE_INT32, 0, rows);
  require_rows("intact_bonds");
  s.has_bonds = file.has("bonds");
  if (s.has_bonds) {
    s.bonds = file.dataset<std::uint32_t>("bonds", H5T_NATIVE_UINT32, 2, rows);
    for (const std::uint32_t index : s.bonds)
      if (index >= n) file.fail("bonds", "a bond refers to a row beyond the particle count");
  }
  s.time_s = file.scalar_attribute<double>("time_s", H5T_NATIVE_DOUBLE);
  s.step = file.scalar_attribute<std::int64_t>("step", H5T_NATIVE_INT64);
  s.body_names = file.string_array_attribute("body_names");
  s.material_names = file.string_array_attribute("material_names");
  if (file.has_attribute("material_mass_kg"))
    s.material_mass_kg = file.double_array_attribute("material_mass_kg");
  return s;
}

std::vector<std::filesystem::path> list_snapshots(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with("snapshot_") && name.ends_with(".h5")) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace hvisim::io
