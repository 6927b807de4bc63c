// A small RAII layer over the HDF5 C API: create or open a file, write and read
// whole 1-D or N x k datasets (with a "units" attribute) and scalar or string
// attributes on the root group. Every failure throws std::runtime_error naming
// the file, the object and HDF5's own reason.
#pragma once

#include <hdf5.h>

#include "io/shared_file.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace hvisim::io {

// Owns an HDF5 identifier and closes it with the matching H5?close function.
class Hdf5Id {
 public:
  using Closer = herr_t (*)(hid_t);
  Hdf5Id(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Hdf5Id(const Hdf5Id&) = delete;
  Hdf5Id& operator=(const Hdf5Id&) = delete;
  ~Hdf5Id() {
    if (id_ >= 0) closer_(id_);
  }
  hid_t get() const { return id_; }
  // Closes now and reports whether HDF5 succeeded (for a file, whose close flushes it).
  bool close() {
    const hid_t id = id_;
    id_ = H5I_INVALID_HID;
    return id < 0 || closer_(id) >= 0;
  }

 private:
  hid_t id_;
  Closer closer_;
};

// The description of the deepest entry on HDF5's error stack (it carries the system
// error, e.g. "No space left on device").
std::string hdf5_error_reason();

// HDF5 native type of a C++ element type.
template <class T>
hid_t hdf5_native_type();
template <>
inline hid_t hdf5_native_type<double>() {
  return H5T_NATIVE_DOUBLE;
}
template <>
inline hid_t hdf5_native_type<std::uint64_t>() {
  return H5T_NATIVE_UINT64;
}
template <>
inline hid_t hdf5_native_type<std::int64_t>() {
  return H5T_NATIVE_INT64;
}
template <>
inline hid_t hdf5_native_type<std::int32_t>() {
  return H5T_NATIVE_INT32;
}
template <>
inline hid_t hdf5_native_type<std::uint32_t>() {
  return H5T_NATIVE_UINT32;
}
template <>
inline hid_t hdf5_native_type<std::uint16_t>() {
  return H5T_NATIVE_UINT16;
}
template <>
inline hid_t hdf5_native_type<float>() {
  return H5T_NATIVE_FLOAT;
}
template <>
inline hid_t hdf5_native_type<std::uint8_t>() {
  return H5T_NATIVE_UINT8;
}

class Hdf5File {
 public:
  static Hdf5File create(const std::filesystem::path& path);  // truncates
  // Created by every process of `sharing`'s group together (io/shared_file.hpp).
  static Hdf5File create(const std::filesystem::path& path, const FileSharing& sharing);
  static Hdf5File open_read_only(const std::filesystem::path& path);
  Hdf5File(Hdf5File&& other) noexcept;
  Hdf5File& operator=(Hdf5File&&) = delete;
  Hdf5File(const Hdf5File&) = delete;
  ~Hdf5File();

  // Flushes and closes; throws if HDF5 reports a failure (e.g. disk full).
  void close();

  // rows x columns elements (columns = 0: a 1-D dataset of `rows`). In a shared file
  // every process passes the same data and the committer writes them.
  template <class T>
  void write(std::string_view name, const T* data, std::size_t rows, std::size_t columns,
             std::string_view units) {
    const RowRuns mine = commits_ ? RowRuns::all(rows) : RowRuns::none(rows);
    write_raw(name, hdf5_native_type<T>(), data, mine, columns, units);
  }
  // This process's rows of a rows.total x columns dataset (data packed, rows.count() x columns).
  template <class T>
  void write_rows(std::string_view name, const T* data, const RowRuns& rows, std::size_t columns,
                  std::string_view units) {
    write_raw(name, hdf5_native_type<T>(), data, rows, columns, units);
  }
  // Reads a whole dataset; checks that it has `columns` columns (0 = 1-D).
  template <class T>
  std::vector<T> read(std::string_view name, std::size_t columns) const {
    std::vector<T> out(element_count(name, columns));
    read_raw(name, hdf5_native_type<T>(), out.data());
    return out;
  }

  void set_attribute(std::string_view name, double value);
  void set_attribute(std::string_view name, std::int64_t value);
  void set_attribute(std::string_view name, std::string_view value);
  double double_attribute(std::string_view name) const;
  std::int64_t integer_attribute(std::string_view name) const;
  std::string string_attribute(std::string_view name) const;
  bool has_attribute(std::string_view name) const;

  const std::filesystem::path& path() const { return path_; }

 private:
  Hdf5File(hid_t id, std::filesystem::path path, hid_t transfer = H5P_DEFAULT, bool commits = true)
      : id_(id), path_(std::move(path)), transfer_(transfer), commits_(commits) {}
  void write_raw(std::string_view name, hid_t type, const void* data, const RowRuns& rows,
                 std::size_t columns, std::string_view units);
  std::size_t element_count(std::string_view name, std::size_t columns) const;
  void read_raw(std::string_view name, hid_t type, void* out) const;
  [[noreturn]] void fail(std::string_view what) const;

  hid_t id_;
  std::filesystem::path path_;
  hid_t transfer_;  // dataset transfer list (collective in a shared file)
  bool commits_;    // false: another process of the group writes the header data
};

}  // namespace hvisim::io
