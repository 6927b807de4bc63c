// Writing files so that no reader ever sees a half-written one.
#pragma once

#include <filesystem>
#include <string_view>

namespace hvisim::io {

// Writes `content` to `path` through a temporary file in the same folder,
// flushed (fsync) and renamed into place. Throws std::runtime_error naming the
// path and the system error on failure; an existing file at `path` is then untouched.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// The temporary name used for `path` (same folder, so rename() is atomic).
std::filesystem::path temporary_path_for(const std::filesystem::path& path);

// Renames `from` onto `to` atomically, after fsync of `from`. Throws on failure.
void commit_temporary(const std::filesystem::path& from, const std::filesystem::path& to);

}  // namespace hvisim::io
