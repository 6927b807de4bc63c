// Writing files so that no reader ever sees a half-written one: write a temporary file in the
// same folder, fsync it, then rename() it onto the final name (atomic on POSIX file systems).
#pragma once

#include <filesystem>
#include <string_view>

namespace hvisim::io {

// Writes `content` to `path` through a temporary file in the same folder,
// flushed (fsync) and renamed into place. Throws std::runtime_error naming the
// path and the system error on failure; the temporary is then removed and an
// existing file at `path` is untouched.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// The temporary name used for `path`: `<folder>/.<name>.tmp.<pid>` (same folder, so rename() is
// atomic; the pid keeps two processes writing the same name apart).
std::filesystem::path temporary_path_for(const std::filesystem::path& path);

// Renames `from` onto `to` atomically, after fsync of `from`, then fsyncs the folder so the
// rename itself survives a crash. Throws std::runtime_error naming both paths on failure,
// after removing `from`; an existing file at `to` is then untouched.
void commit_temporary(const std::filesystem::path& from, const std::filesystem::path& to);

}  // namespace hvisim::io
