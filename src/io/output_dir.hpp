// Checking, before a run starts, that its output folder can be created and written.
//
// hvisim calls this once the scenario is valid and before it writes anything, so that "-o /proc/x", a
// path under a regular file, a read-only or full file system is a clear error up front rather than a
// failure in the middle of a run. Existing files in the folder (an earlier run's results) are not touched.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace hvisim::io {

// The output folder cannot be used; what() names the folder and the reason. hvisim exits with 2 (bad input).
struct OutputDirError : std::runtime_error {
  explicit OutputDirError(const std::string& message) : std::runtime_error(message) {}
};

// Creates `dir` (and missing parents) if needed and checks that a file can be created, written, flushed to
// disk (fsync) and removed in it; with required_bytes > 0 also that the file system has that much free.
// Throws OutputDirError otherwise, after removing any folder it created itself.
void ensure_writable_output_dir(const std::filesystem::path& dir, std::uintmax_t required_bytes = 0);

}  // namespace hvisim::io
