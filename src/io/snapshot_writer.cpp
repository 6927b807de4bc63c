// SnapshotSeries: writes one HDF5 file per frame with the HDF5 C API and keeps the XDMF 3
// index of the series up to date (layout in snapshot_writer.hpp).
#include "io/snapshot_writer.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <array>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <utility>

#include "io/atomic_file.hpp"
#include "io/hdf5_file.hpp"

namespace hvisim::io {
namespace {

constexpr std::string_view kFormatName = "hvisim-snapshot";
constexpr std::int32_t kFormatVersion = 1;

// Writes the datasets and attributes of one snapshot into a new HDF5 file; every failing
// HDF5 call throws std::runtime_error naming `reported` (the final path) and the call.
class SnapshotFileWriter {
 public:
  SnapshotFileWriter(const std::filesystem::path& file, const std::filesystem::path& reported,
                     const FileSharing& sharing)
      : reported_(reported),
        file_(check(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, sharing.access), "create"), H5Fclose),
        transfer_(sharing.transfer),
        vlen_string_(check(H5Tcopy(H5T_C_S1), "string type"), H5Tclose) {
    check(H5Tset_size(vlen_string_.get(), H5T_VARIABLE), "string size");
    check(H5Tset_cset(vlen_string_.get(), H5T_CSET_UTF8), "string charset");
  }

  // A 1-D (columns == 0) or rows.total x columns dataset with a "units" attribute, of
  // which this process writes `rows`.
  void dataset(const char* name, hid_t file_type, hid_t memory_type, const RowRuns& rows, std::size_t columns,
               const void* data, std::string_view units) {
    Hdf5Id set(check(create_and_write_rows(file_.get(), name, file_type, memory_type, rows, columns, data,
                                           transfer_),
                     name),
               H5Dclose);
    string_attribute(set.get(), "units", units);
  }

  void scalar_attribute(const char* name, hid_t file_type, hid_t memory_type, const void* value) {
    Hdf5Id space(check(H5Screate(H5S_SCALAR), name), H5Sclose);
    Hdf5Id attribute(
        check(H5Acreate2(file_.get(), name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), name),
        H5Aclose);
    check(H5Awrite(attribute.get(), memory_type, value), name);
  }

  void array_attribute(const char* name, const double* values, std::size_t count) {
    const hsize_t size = count;
    Hdf5Id space(check(H5Screate_simple(1, &size, nullptr), name), H5Sclose);
    Hdf5Id attribute(
        check(H5Acreate2(file_.get(), name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), name),
        H5Aclose);
    if (count > 0) check(H5Awrite(attribute.get(), H5T_NATIVE_DOUBLE, values), name);
  }

  void string_attribute(hid_t owner, const char* name, std::string_view value) {
    const std::string text(value);
    const char* pointer = text.c_str();
    Hdf5Id space(check(H5Screate(H5S_SCALAR), name), H5Sclose);
    Hdf5Id attribute(
        check(H5Acreate2(owner, name, vlen_string_.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), name),
        H5Aclose);
    check(H5Awrite(attribute.get(), vlen_string_.get(), &pointer), name);
  }

  void string_array_attribute(const char* name, const std::vector<std::string>& values) {
    std::vector<const char*> pointers;
    pointers.reserve(values.size());
    for (const std::string& value : values) pointers.push_back(value.c_str());
    const hsize_t size = values.size();
    Hdf5Id space(check(H5Screate_simple(1, &size, nullptr), name), H5Sclose);
    Hdf5Id attribute(
        check(H5Acreate2(file_.get(), name, vlen_string_.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), name),
        H5Aclose);
    if (!values.empty()) check(H5Awrite(attribute.get(), vlen_string_.get(), pointers.data()), name);
  }

  hid_t root() const { return file_.get(); }

  void close() {
    if (!file_.close()) fail("close (flush)");
  }

 private:
  template <typename Id>
  Id check(Id result, std::string_view what) const {
    if (result < 0) fail(what);
    return result;
  }
  [[noreturn]] void fail(std::string_view what) const {
    throw std::runtime_error(fmt::format("cannot write snapshot {}: HDF5 call for '{}' failed: {}",
                                         reported_.string(), what, hdf5_error_reason()));
  }

  std::filesystem::path reported_;
  Hdf5Id file_;
  hid_t transfer_;
  Hdf5Id vlen_string_;
};

void require_arrays(const SnapshotFrame& frame) {
  if (frame.count == 0) return;
  const std::array<const void*, 13> arrays{
      frame.id,   frame.x_m,  frame.y_m,  frame.z_m,  frame.vx_m_per_s, frame.vy_m_per_s,  frame.vz_m_per_s,
      frame.x0_m, frame.y0_m, frame.z0_m, frame.body, frame.material,   frame.intact_bonds};
  for (const void* array : arrays) {
    if (array == nullptr) throw std::invalid_argument("SnapshotFrame: an array is null while count > 0");
  }
  if (frame.bond_count > 0 && frame.bond_pairs == nullptr)
    throw std::invalid_argument("SnapshotFrame: bond_pairs is null while bond_count > 0");
  if ((frame.particle_rows && frame.particle_rows->count() != frame.count) ||
      (frame.bond_rows && frame.bond_rows->count() != frame.bond_count))
    throw std::invalid_argument("SnapshotFrame: the rows to write disagree with count or bond_count");
  for (std::size_t b = 0; b < 2 * frame.bond_count; ++b) {
    if (frame.bond_pairs[b] >= frame.total_count())
      throw std::invalid_argument("SnapshotFrame: a bond refers to a particle beyond count");
  }
  if (frame.material_count > 0 && frame.material_mass_kg == nullptr)
    throw std::invalid_argument("SnapshotFrame: material_mass_kg is null while material_count > 0");
}

void interleave(std::vector<double>& xyz, std::size_t count, const double* x, const double* y,
                const double* z) {
  xyz.resize(3 * count);
  for (std::size_t i = 0; i < count; ++i) {
    xyz[3 * i] = x[i];
    xyz[3 * i + 1] = y[i];
    xyz[3 * i + 2] = z[i];
  }
}

std::string data_item(std::string_view file_name, std::string_view dataset, std::size_t count, bool vector,
                      std::string_view number_type, int precision_bytes) {
  return fmt::format(
      R"(<DataItem Dimensions="{}{}" NumberType="{}" Precision="{}" Format="HDF">{}:/{}</DataItem>)", count,
      vector ? " 3" : "", number_type, precision_bytes, file_name, dataset);
}

std::string xdmf_attribute(std::string_view file_name, std::string_view name, std::size_t count, bool vector,
                           std::string_view number_type, int precision_bytes) {
  return fmt::format(
      "        <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Node\">\n          {}\n        "
      "</Attribute>\n",
      name, vector ? "Vector" : "Scalar",
      data_item(file_name, name, count, vector, number_type, precision_bytes));
}

}  // namespace

SnapshotSeries::SnapshotSeries(std::filesystem::path dir, std::vector<std::string> body_names,
                               std::vector<std::string> material_names)
    : dir_(std::move(dir)),
      index_path_(dir_ / "snapshots.xdmf"),
      body_names_(std::move(body_names)),
      material_names_(std::move(material_names)) {
  std::error_code error;
  std::filesystem::create_directories(dir_, error);
  if (error) {
    throw std::runtime_error(
        fmt::format("cannot create snapshot folder {}: {}", dir_.string(), error.message()));
  }
}

void SnapshotSeries::write(const SnapshotFrame& frame, const FileSharing& sharing) {
  require_arrays(frame);
  const Entry entry{fmt::format("snapshot_{:06d}.h5", entries_.size()), frame.time_s, frame.total_count()};
  const std::filesystem::path final_path = dir_ / entry.file_name;
  const std::filesystem::path temporary = sharing.temporary_for(final_path);
  const std::size_t n = frame.count;
  const RowRuns particle_rows = frame.particle_rows ? *frame.particle_rows : RowRuns::all(n);
  const RowRuns bond_rows = frame.bond_rows ? *frame.bond_rows : RowRuns::all(frame.bond_count);
  try {
    SnapshotFileWriter file(temporary, final_path, sharing);
    interleave(xyz_buffer_, n, frame.x_m, frame.y_m, frame.z_m);
    file.dataset("position", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, particle_rows, 3, xyz_buffer_.data(), "m");
    interleave(xyz_buffer_, n, frame.vx_m_per_s, frame.vy_m_per_s, frame.vz_m_per_s);
    file.dataset("velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, particle_rows, 3, xyz_buffer_.data(), "m/s");
    interleave(xyz_buffer_, n, frame.x0_m, frame.y0_m, frame.z0_m);
    file.dataset("original_position", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, particle_rows, 3, xyz_buffer_.data(),
                 "m");
    file.dataset("id", H5T_STD_U64LE, H5T_NATIVE_UINT64, particle_rows, 0, frame.id, "1");
    file.dataset("body", H5T_STD_I32LE, H5T_NATIVE_INT32, particle_rows, 0, frame.body, "1");
    file.dataset("material", H5T_STD_I32LE, H5T_NATIVE_INT32, particle_rows, 0, frame.material, "1");
    file.dataset("intact_bonds", H5T_STD_I32LE, H5T_NATIVE_INT32, particle_rows, 0, frame.intact_bonds, "1");
    vertex_index_.clear();  // each written row's own index
    for (const auto& run : particle_rows.runs)
      for (std::uint64_t row = run[0]; row < run[0] + run[1]; ++row)
        vertex_index_.push_back(static_cast<std::int64_t>(row));
    file.dataset("vertex_index", H5T_STD_I64LE, H5T_NATIVE_INT64, particle_rows, 0, vertex_index_.data(),
                 "1");
    file.dataset("bonds", H5T_STD_U32LE, H5T_NATIVE_UINT32, bond_rows, 2, frame.bond_pairs, "1");
    if (frame.material_mass_kg != nullptr)
      file.array_attribute("material_mass_kg", frame.material_mass_kg, frame.material_count);
    file.scalar_attribute("time_s", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &frame.time_s);
    file.scalar_attribute("step", H5T_STD_I64LE, H5T_NATIVE_INT64, &frame.step);
    file.scalar_attribute("format_version", H5T_STD_I32LE, H5T_NATIVE_INT32, &kFormatVersion);
    file.string_attribute(file.root(), "format", kFormatName);
    file.string_array_attribute("body_names", body_names_);
    file.string_array_attribute("material_names", material_names_);
    file.close();
  } catch (...) {
    std::error_code ignored;
    if (sharing.commits) std::filesystem::remove(temporary, ignored);
    throw;
  }
  sharing.barrier();  // every process's rows are in the file
  if (sharing.commits) commit_temporary(temporary, final_path);
  entries_.push_back(entry);
  if (!sharing.commits) return;

  try {
    write_index();
  } catch (...) {
    entries_.pop_back();
    throw;
  }
}

void SnapshotSeries::write_index() const {
  std::string xml =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<Xdmf Version=\"3.0\">\n"
      "  <Domain>\n"
      "    <Grid Name=\"snapshots\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const Entry& entry : entries_) {
    const std::string_view file = entry.file_name;
    const std::size_t n = entry.count;
    xml += fmt::format("      <Grid Name=\"{}\" GridType=\"Uniform\">\n", file.substr(0, file.size() - 3));
    xml += fmt::format("        <Time Value=\"{}\"/>\n", entry.time_s);
    xml += fmt::format(
        "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" NodesPerElement=\"1\">\n"
        "          {}\n        </Topology>\n",
        n, data_item(file, "vertex_index", n, false, "Int", 8));
    xml += fmt::format("        <Geometry GeometryType=\"XYZ\">\n          {}\n        </Geometry>\n",
                       data_item(file, "position", n, true, "Float", 8));
    xml += xdmf_attribute(file, "velocity", n, true, "Float", 8);
    xml += xdmf_attribute(file, "original_position", n, true, "Float", 8);
    // Declared Int 8 although stored as uint64: ParaView 5.11 reads "UInt 8" as 32-bit and
    // saturates ids above 2^32, while "Int 8" arrives exact below 2^63.
    xml += xdmf_attribute(file, "id", n, false, "Int", 8);
    xml += xdmf_attribute(file, "body", n, false, "Int", 4);
    xml += xdmf_attribute(file, "material", n, false, "Int", 4);
    xml += xdmf_attribute(file, "intact_bonds", n, false, "Int", 4);
    xml += "      </Grid>\n";
  }
  xml += "    </Grid>\n  </Domain>\n</Xdmf>\n";
  write_file_atomically(index_path_, xml);
}

void SnapshotSeries::resume_after(const std::vector<double>& times_s,
                                  const std::vector<std::size_t>& counts) {
  if (times_s.size() != counts.size())
    throw std::invalid_argument("resume_after: times and counts differ in length");
  entries_.clear();
  for (std::size_t k = 0; k < times_s.size(); ++k)
    entries_.push_back({fmt::format("snapshot_{:06d}.h5", k), times_s[k], counts[k]});
}

}  // namespace hvisim::io
