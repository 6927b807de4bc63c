// ensure_writable_output_dir: create the folder chain, then write, fsync and remove a probe file.
#include "io/output_dir.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>
#include <vector>

namespace hvisim::io {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kProbeBytes = 4096;

[[noreturn]] void fail(const fs::path& dir, const std::string& reason) {
  throw OutputDirError(fmt::format("error: cannot use output folder {}: {}", dir.string(), reason));
}

// The folders of `dir` that do not exist yet, outermost first; throws if an existing part is not a folder.
std::vector<fs::path> missing_folders(const fs::path& dir) {
  std::vector<fs::path> missing;
  for (fs::path part = dir; !part.empty(); part = part.parent_path()) {
    std::error_code error;
    const fs::file_status status = fs::status(part, error);
    if (fs::exists(status)) {
      if (!fs::is_directory(status))
        fail(dir, part == dir ? std::string("it exists and is not a folder")
                              : fmt::format("{} is a file, not a folder", part.string()));
      break;
    }
    if (error && error != std::errc::no_such_file_or_directory && error != std::errc::not_a_directory)
      fail(dir, fmt::format("cannot look at {}: {}", part.string(), error.message()));
    missing.insert(missing.begin(), part);
    if (part == part.parent_path()) break;
  }
  return missing;
}

// Removes the folders this call created (innermost first), if they are still empty.
void remove_created(const std::vector<fs::path>& created) {
  for (auto it = created.rbegin(); it != created.rend(); ++it) {
    std::error_code ignored;
    fs::remove(*it, ignored);
  }
}

// Creates, writes, fsyncs and removes a uniquely named file in dir; returns the errno text on failure.
std::string probe_write(const fs::path& dir) {
  const fs::path probe = dir / fmt::format(".hvisim_write_test.{}", ::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return fmt::format("cannot create a file in it: {}", std::strerror(errno));
  const std::vector<char> bytes(kProbeBytes, '\0');
  int error = 0;
  for (std::size_t done = 0; done < bytes.size() && error == 0;) {
    const ssize_t written = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (written < 0 && errno != EINTR) error = errno;
    if (written == 0) error = ENOSPC;
    if (written > 0) done += static_cast<std::size_t>(written);
  }
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  ::unlink(probe.c_str());
  return error == 0 ? std::string() : fmt::format("cannot write a file in it: {}", std::strerror(error));
}

}  // namespace

void ensure_writable_output_dir(const fs::path& dir, std::uintmax_t required_bytes) {
  const fs::path target = fs::absolute(dir).lexically_normal();
  const std::vector<fs::path> missing = missing_folders(target);
  std::vector<fs::path> created;
  for (const fs::path& folder : missing) {
    std::error_code error;
    if (!fs::create_directory(folder, error) && error) {
      remove_created(created);
      fail(target, fmt::format("cannot create {}: {}", folder.string(), error.message()));
    }
    created.push_back(folder);
  }
  if (const std::string problem = probe_write(target); !problem.empty()) {
    remove_created(created);
    fail(target, problem);
  }
  if (required_bytes > 0) {
    std::error_code error;
    const fs::space_info space = fs::space(target, error);
    if (!error && space.available < required_bytes) {
      remove_created(created);
      fail(target, fmt::format("the run needs about {} MiB and only {} MiB are free there",
                               required_bytes >> 20, space.available >> 20));
    }
  }
}

}  // namespace hvisim::io
