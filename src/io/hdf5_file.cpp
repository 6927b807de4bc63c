#include "io/hdf5_file.hpp"

#include <fmt/format.h>

#include <array>
#include <stdexcept>

namespace hvisim::io {
namespace {

// HDF5 prints its error stack to stderr by default; we report errors ourselves.
void silence_hdf5() {
  static const bool silenced = [] { return H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr) >= 0; }();
  (void)silenced;
}

}  // namespace

std::string hdf5_error_reason() {
  std::string description = "no detail from HDF5";
  const H5E_walk2_t keep_first = [](unsigned depth, const H5E_error2_t* error, void* out) -> herr_t {
    if (depth == 0 && error->desc != nullptr) *static_cast<std::string*>(out) = error->desc;
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keep_first, &description);
  return description;
}

Hdf5File Hdf5File::create(const std::filesystem::path& path) {
  silence_hdf5();
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (id < 0)
    throw std::runtime_error(fmt::format("cannot create {}: {}", path.string(), hdf5_error_reason()));
  return Hdf5File(id, path);
}

Hdf5File Hdf5File::create(const std::filesystem::path& path, const FileSharing& sharing) {
  silence_hdf5();
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, sharing.access);
  if (id < 0)
    throw std::runtime_error(fmt::format("cannot create {}: {}", path.string(), hdf5_error_reason()));
  return Hdf5File(id, path, sharing.transfer, sharing.commits);
}

Hdf5File Hdf5File::open_read_only(const std::filesystem::path& path) {
  silence_hdf5();
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw std::runtime_error(
        fmt::format("{} is not an HDF5 file (missing, foreign or damaged)", path.string()));
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) throw std::runtime_error(fmt::format("cannot open {}: {}", path.string(), hdf5_error_reason()));
  return Hdf5File(id, path);
}

Hdf5File::Hdf5File(Hdf5File&& other) noexcept
    : id_(other.id_), path_(std::move(other.path_)), transfer_(other.transfer_), commits_(other.commits_) {
  other.id_ = H5I_INVALID_HID;
}

Hdf5File::~Hdf5File() {
  if (id_ >= 0) H5Fclose(id_);
}

void Hdf5File::close() {
  const hid_t id = id_;
  id_ = H5I_INVALID_HID;
  if (id >= 0 && H5Fclose(id) < 0) fail("closing the file");
}

void Hdf5File::fail(std::string_view what) const {
  throw std::runtime_error(fmt::format("{}: {}: {}", path_.string(), what, hdf5_error_reason()));
}

void Hdf5File::write_raw(std::string_view name, hid_t type, const void* data, const RowRuns& rows,
                         std::size_t columns, std::string_view units) {
  const std::string n(name);
  Hdf5Id set(create_and_write_rows(id_, n.c_str(), type, type, rows, columns, data, transfer_), H5Dclose);
  if (set.get() < 0) fail("writing dataset " + n);
  Hdf5Id str(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(str.get(), units.size() + 1);
  Hdf5Id scalar(H5Screate(H5S_SCALAR), H5Sclose);
  Hdf5Id attr(H5Acreate2(set.get(), "units", str.get(), scalar.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  const std::string u(units);
  if (attr.get() < 0 || H5Awrite(attr.get(), str.get(), u.c_str()) < 0) fail("units of " + n);
}

std::size_t Hdf5File::element_count(std::string_view name, std::size_t columns) const {
  const std::string n(name);
  Hdf5Id set(H5Dopen2(id_, n.c_str(), H5P_DEFAULT), H5Dclose);
  if (set.get() < 0) fail("missing dataset " + n);
  Hdf5Id space(H5Dget_space(set.get()), H5Sclose);
  std::array<hsize_t, 2> dims{0, 0};
  const int rank = H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  if (rank != (columns == 0 ? 1 : 2) || (columns != 0 && dims[1] != columns))
    fail(fmt::format("dataset {} has an unexpected shape", n));
  return static_cast<std::size_t>(dims[0]) * (columns == 0 ? 1 : columns);
}

void Hdf5File::read_raw(std::string_view name, hid_t type, void* out) const {
  const std::string n(name);
  Hdf5Id set(H5Dopen2(id_, n.c_str(), H5P_DEFAULT), H5Dclose);
  if (set.get() < 0 || H5Dread(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0)
    fail("reading dataset " + n);
}

namespace {

void write_scalar_attribute(hid_t file, const std::string& name, hid_t type, const void* value) {
  Hdf5Id scalar(H5Screate(H5S_SCALAR), H5Sclose);
  Hdf5Id attr(H5Acreate2(file, name.c_str(), type, scalar.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (attr.get() < 0 || H5Awrite(attr.get(), type, value) < 0)
    throw std::runtime_error(fmt::format("attribute {}: {}", name, hdf5_error_reason()));
}

}  // namespace

void Hdf5File::set_attribute(std::string_view name, double value) {
  write_scalar_attribute(id_, std::string(name), H5T_NATIVE_DOUBLE, &value);
}

void Hdf5File::set_attribute(std::string_view name, std::int64_t value) {
  write_scalar_attribute(id_, std::string(name), H5T_NATIVE_INT64, &value);
}

void Hdf5File::set_attribute(std::string_view name, std::string_view value) {
  Hdf5Id str(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(str.get(), value.size() + 1);
  const std::string v(value);
  write_scalar_attribute(id_, std::string(name), str.get(), v.c_str());
}

bool Hdf5File::has_attribute(std::string_view name) const {
  return H5Aexists(id_, std::string(name).c_str()) > 0;
}

double Hdf5File::double_attribute(std::string_view name) const {
  const std::string n(name);
  Hdf5Id attr(H5Aopen(id_, n.c_str(), H5P_DEFAULT), H5Aclose);
  double v = 0;
  if (attr.get() < 0 || H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v) < 0) fail("missing attribute " + n);
  return v;
}

std::int64_t Hdf5File::integer_attribute(std::string_view name) const {
  const std::string n(name);
  Hdf5Id attr(H5Aopen(id_, n.c_str(), H5P_DEFAULT), H5Aclose);
  std::int64_t v = 0;
  if (attr.get() < 0 || H5Aread(attr.get(), H5T_NATIVE_INT64, &v) < 0) fail("missing attribute " + n);
  return v;
}

std::string Hdf5File::string_attribute(std::string_view name) const {
  const std::string n(name);
  Hdf5Id attr(H5Aopen(id_, n.c_str(), H5P_DEFAULT), H5Aclose);
  if (attr.get() < 0) fail("missing attribute " + n);
  Hdf5Id type(H5Aget_type(attr.get()), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0)
    fail("attribute " + n + " is not a fixed-length string");
  std::string value(H5Tget_size(type.get()), '\0');
  if (H5Aread(attr.get(), type.get(), value.data()) < 0) fail("reading attribute " + n);
  value.resize(value.find('\0') == std::string::npos ? value.size() : value.find('\0'));
  return value;
}

}  // namespace hvisim::io
