// Resident memory of this process, from /proc/self (Linux). Used by the benchmark
// to report bytes per particle; 0 where the figures cannot be read.
#pragma once

#include <cstddef>

namespace hvisim {

// Current resident set size (VmRSS), bytes.
std::size_t resident_bytes();

// Peak resident set size since the process started or since the last reset (VmHWM), bytes.
std::size_t peak_resident_bytes();

// Memory the kernel says is available for new allocations (MemAvailable), bytes.
std::size_t available_memory_bytes();

// Resets the peak to the current resident size (writes 5 to /proc/self/clear_refs).
// Returns false where the kernel does not allow it; the peak then counts from the start.
bool reset_peak_resident();

}  // namespace hvisim
