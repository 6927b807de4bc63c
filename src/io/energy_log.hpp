// Energy and momentum log of a run: one CSV row per sample, flushed as it is written so a
// crash loses at most the row being written. Numbers use the shortest representation that
// reads back to the same double.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace hvisim::io {

// One sample. Energies in J, momentum components in kg m/s.
struct EnergyRow {
  double time_s, kinetic_J, pair_J, bond_J, broken_J, total_J;
  double px, py, pz;  // total momentum, kg m/s
  std::int64_t bonds_intact;
};

class EnergyLog {
 public:
  // The CSV header line (without the newline).
  static constexpr const char* kHeader =
      "time_s,kinetic_J,pair_J,bond_J,broken_J,total_J,px_kg_m_per_s,py_kg_m_per_s,pz_kg_m_per_s,bonds_"
      "intact";

  // Creates (or truncates) `path` and writes the header. Throws std::runtime_error naming the path.
  explicit EnergyLog(std::filesystem::path path);

  // Continues the log of an interrupted run: keeps the header and the rows with
  // time_s <= up_to_time_s (rewriting the file atomically), then appends after them.
  static EnergyLog continue_after(std::filesystem::path path, double up_to_time_s);

  // Appends one row and flushes it. Throws std::runtime_error naming the path.
  void append(const EnergyRow& row);

  const std::filesystem::path& path() const { return path_; }

 private:
  struct FileCloser {
    void operator()(std::FILE* file) const { std::fclose(file); }
  };
  EnergyLog(std::filesystem::path path, const char* mode);
  void write_line(const std::string& line);

  std::filesystem::path path_;
  std::unique_ptr<std::FILE, FileCloser> file_;
};

}  // namespace hvisim::io
