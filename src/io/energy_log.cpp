// EnergyLog: CSV energy/momentum log, one flushed row per sample (see energy_log.hpp).
#include "io/energy_log.hpp"

#include "io/atomic_file.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

namespace hvisim::io {

EnergyLog::EnergyLog(std::filesystem::path path, const char* mode)
    : path_(std::move(path)), file_(std::fopen(path_.c_str(), mode)) {
  if (!file_) {
    throw std::runtime_error(
        fmt::format("cannot open energy log {}: {}", path_.string(), std::strerror(errno)));
  }
}

EnergyLog::EnergyLog(std::filesystem::path path) : EnergyLog(std::move(path), "w") {
  write_line(fmt::format("{}\n", kHeader));
}

EnergyLog EnergyLog::continue_after(std::filesystem::path path, double up_to_time_s) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("cannot read energy log {} to continue it", path.string()));
  std::string kept = fmt::format("{}\n", kHeader);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const double t = std::strtod(line.c_str(), nullptr);
    if (line.find(',') == std::string::npos || t > up_to_time_s) break;
    kept += line + "\n";
  }
  in.close();
  write_file_atomically(path, kept);
  return EnergyLog(std::move(path), "a");
}

void EnergyLog::append(const EnergyRow& row) {
  write_line(fmt::format("{},{},{},{},{},{},{},{},{},{}\n", row.time_s, row.kinetic_J, row.pair_J, row.bond_J,
                         row.broken_J, row.total_J, row.px, row.py, row.pz, row.bonds_intact));
}

void EnergyLog::write_line(const std::string& line) {
  if (std::fwrite(line.data(), 1, line.size(), file_.get()) != line.size() || std::fflush(file_.get()) != 0) {
    throw std::runtime_error(
        fmt::format("cannot write energy log {}: {}", path_.string(), std::strerror(errno)));
  }
}

}  // namespace hvisim::io
