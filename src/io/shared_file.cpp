#include "io/shared_file.hpp"

#include "io/atomic_file.hpp"
#include "io/hdf5_file.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace hvisim::io {

std::filesystem::path FileSharing::temporary_for(const std::filesystem::path& final_path) const {
  if (!shared()) return temporary_path_for(final_path);
  return final_path.parent_path() / fmt::format(".{}.tmp.{}", final_path.filename().string(), committer_pid);
}

std::uint64_t RowRuns::count() const {
  std::uint64_t n = 0;
  for (const auto& run : runs) n += run[1];
  return n;
}

RowRuns RowRuns::block(std::uint64_t first, std::uint64_t count, std::uint64_t total) {
  if (first + count > total) throw std::invalid_argument("RowRuns::block: rows beyond the total");
  RowRuns r{total, {}};
  if (count > 0) r.runs.push_back({first, count});
  return r;
}

RowRuns RowRuns::of_rows(const std::vector<std::uint64_t>& rows, std::uint64_t total) {
  RowRuns r{total, {}};
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k] >= total || (k > 0 && rows[k] <= rows[k - 1]))
      throw std::invalid_argument(
          fmt::format("RowRuns::of_rows: row {} is not ascending or not below {}", rows[k], total));
    if (!r.runs.empty() && r.runs.back()[0] + r.runs.back()[1] == rows[k])
      ++r.runs.back()[1];
    else
      r.runs.push_back({rows[k], 1});
  }
  return r;
}

hid_t create_and_write_rows(hid_t file, const char* name, hid_t file_type, hid_t memory_type,
                            const RowRuns& rows, std::size_t columns, const void* data, hid_t transfer) {
  const int rank = columns == 0 ? 1 : 2;
  const std::array<hsize_t, 2> dims{rows.total, columns};
  Hdf5Id file_space(H5Screate_simple(rank, dims.data(), nullptr), H5Sclose);
  if (file_space.get() < 0) return -1;
  const hid_t set =
      H5Dcreate2(file, name, file_type, file_space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (set < 0) return -1;
  // Every process calls H5Dwrite (collective with MPI-IO), those without rows with an
  // empty selection.
  const std::uint64_t local = rows.count();
  bool ok = true;
  if (local == rows.total && rows.runs.size() <= 1) {
    if (local > 0) ok = H5Dwrite(set, memory_type, H5S_ALL, H5S_ALL, transfer, data) >= 0;
  } else {
    const std::array<hsize_t, 2> memory_dims{local > 0 ? local : 1, columns};
    Hdf5Id memory_space(H5Screate_simple(rank, memory_dims.data(), nullptr), H5Sclose);
    ok = memory_space.get() >= 0;
    if (ok && local == 0)
      ok = H5Sselect_none(memory_space.get()) >= 0 && H5Sselect_none(file_space.get()) >= 0;
    for (std::size_t k = 0; ok && k < rows.runs.size(); ++k) {
      const std::array<hsize_t, 2> start{rows.runs[k][0], 0};
      const std::array<hsize_t, 2> count{rows.runs[k][1], columns};
      ok = H5Sselect_hyperslab(file_space.get(), k == 0 ? H5S_SELECT_SET : H5S_SELECT_OR, start.data(),
                               nullptr, count.data(), nullptr) >= 0;
    }
    if (ok) ok = H5Dwrite(set, memory_type, memory_space.get(), file_space.get(), transfer, data) >= 0;
  }
  if (!ok) {
    H5Dclose(set);
    return -1;
  }
  return set;
}

}  // namespace hvisim::io
