#include "core/process_memory.hpp"

#include <fstream>
#include <string>

namespace hvisim {
namespace {

// The value of a "Key:   1234 kB" line of a /proc file, in bytes (0 if absent).
std::size_t proc_kib(const char* file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key + ":", 0) != 0) continue;
    try {
      return static_cast<std::size_t>(std::stoull(line.substr(key.size() + 1))) * 1024;
    } catch (const std::exception&) {
      return 0;
    }
  }
  return 0;
}

}  // namespace

std::size_t resident_bytes() { return proc_kib("/proc/self/status", "VmRSS"); }
std::size_t peak_resident_bytes() { return proc_kib("/proc/self/status", "VmHWM"); }
std::size_t available_memory_bytes() { return proc_kib("/proc/meminfo", "MemAvailable"); }

bool reset_peak_resident() {
  std::ofstream clear("/proc/self/clear_refs");
  if (!clear) return false;
  clear << "5";
  clear.flush();
  return static_cast<bool>(clear);
}

}  // namespace hvisim
