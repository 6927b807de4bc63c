// Atomic file replacement: temporary file + fsync + rename (see atomic_file.hpp).
#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

namespace hvisim::io {
namespace {

[[noreturn]] void throw_errno(std::string_view action, const std::filesystem::path& path, int error) {
  throw std::runtime_error(fmt::format("cannot {} {}: {}", action, path.string(), std::strerror(error)));
}

void remove_quietly(const std::filesystem::path& path) {
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
}

// fsync of an existing file or folder, by path. Returns 0 or the errno value.
int fsync_path(const std::filesystem::path& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) return errno;
  const int error = ::fsync(fd) == 0 ? 0 : errno;
  ::close(fd);
  return error;
}

// Renames an fsynced temporary onto its final name and makes the rename durable.
void rename_into_place(const std::filesystem::path& from, const std::filesystem::path& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0) {
    const int error = errno;
    remove_quietly(from);
    throw_errno(fmt::format("rename {} onto", from.string()), to, error);
  }
  const std::filesystem::path folder = to.has_parent_path() ? to.parent_path() : ".";
  if (const int error = fsync_path(folder, O_RDONLY | O_DIRECTORY); error != 0) {
    throw_errno("fsync the folder of", to, error);
  }
}

}  // namespace

std::filesystem::path temporary_path_for(const std::filesystem::path& path) {
  return path.parent_path() / fmt::format(".{}.tmp.{}", path.filename().string(), ::getpid());
}

void commit_temporary(const std::filesystem::path& from, const std::filesystem::path& to) {
  if (const int error = fsync_path(from, O_RDONLY); error != 0) {
    remove_quietly(from);
    throw_errno(fmt::format("fsync {} before renaming it onto", from.string()), to, error);
  }
  rename_into_place(from, to);
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path temporary = temporary_path_for(path);
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) throw_errno("create a temporary file for", path, errno);

  const bool written = std::fwrite(content.data(), 1, content.size(), file) == content.size() &&
                       std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
  const int error = errno;
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    const int reported = written ? errno : error;
    remove_quietly(temporary);
    throw_errno("write", path, reported);
  }
  rename_into_place(temporary, path);
}

}  // namespace hvisim::io
