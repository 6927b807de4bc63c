// EnergyLog: CSV energy/momentum log, one flushed row per sample (see energy_log.hpp).
#include "io/energy_log.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

namespace hvisim::io {

EnergyLog::EnergyLog(std::filesystem::path path)
    : path_(std::move(path)), file_(std::fopen(path_.c_str(), "w")) {
  if (!file_) {
    throw std::runtime_error(
        fmt::format("cannot open energy log {}: {}", path_.string(), std::strerror(errno)));
  }
  write_line(fmt::format("{}\n", kHeader));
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
