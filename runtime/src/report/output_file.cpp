#include "report/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace mssp {
namespace {

// The file that gets replaced: `path` with its symbolic links followed (a link stays a link and
// its target gets the new contents), or `path` itself when it does not exist yet.
std::string target_of(const std::string& path) {
  char* resolved = realpath(path.c_str(), nullptr);
  if (!resolved) return path;
  std::string target = resolved;
  std::free(resolved);
  return target;
}

std::string folder_of(const std::string& file) {
  const std::size_t slash = file.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : file.substr(0, slash);
}

// A new, empty, uniquely named file beside `target`: its descriptor (negative on failure, errno
// set) and its name in `name`.
int make_temporary(const std::string& target, std::string& name) {
  const std::size_t slash = target.find_last_of('/');
  const std::string base = slash == std::string::npos ? target : target.substr(slash + 1);
  name = folder_of(target) + "/." + base + ".mssp-XXXXXX";
  return mkstemp(name.data());
}

// Sends all of `text` to `fd`, then syncs it (a full disk or a quota may only tell then).
bool write_all(int fd, const std::string& text) {
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return fsync(fd) == 0;
}

}  // namespace

std::string resolved_path(const std::string& path) {
  struct stat info;
  if (stat(path.c_str(), &info) == 0) return target_of(path);
  return target_of(folder_of(path)) + "/" + path.substr(path.find_last_of('/') + 1);
}

std::string why_not_replaceable(const std::string& path) {
  if (path.back() == '/') return "it names a folder";
  struct stat info;
  if (lstat(path.c_str(), &info) == 0 && S_ISLNK(info.st_mode) && stat(path.c_str(), &info) != 0)
    return "it is a symbolic link to a file that does not exist";
  const std::string target = target_of(path);
  if (stat(target.c_str(), &info) == 0) {
    if (S_ISDIR(info.st_mode)) return "it is a folder";
    if (!S_ISREG(info.st_mode)) return "it is not a regular file (a device, a pipe or a socket)";
  }
  const std::string folder = folder_of(target);
  if (stat(folder.c_str(), &info) != 0) return "its folder " + folder + " does not exist";
  if (!S_ISDIR(info.st_mode)) return folder + " is not a folder";
  std::string probe;
  const int fd = make_temporary(target, probe);
  if (fd < 0) return "its folder " + folder + " takes no new file (" + std::strerror(errno) + ")";
  close(fd);
  unlink(probe.c_str());
  return "";
}

void replace_file(const std::string& path, const std::string& text, const std::string& what) {
  const std::string target = target_of(path);
  auto failed = [&](const std::string& temporary) {
    const std::string reason = std::strerror(errno);
    if (!temporary.empty()) unlink(temporary.c_str());
    throw std::runtime_error("cannot write " + what + " to '" + path + "': " + reason);
  };
  // Past `ulimit -f` a write fails with EFBIG instead of the signal killing the master.
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);
  std::string temporary;
  const int fd = make_temporary(target, temporary);
  if (fd < 0) {
    std::signal(SIGXFSZ, previous);
    failed("");
  }
  // The permission bits of the file it replaces, else those of a new file (mkstemp gives 0600).
  struct stat existing;
  mode_t mode = 0;
  if (stat(target.c_str(), &existing) == 0) {
    mode = existing.st_mode & 07777;
  } else {
    const mode_t mask = umask(0);
    umask(mask);
    mode = 0666 & ~mask;
  }
  const bool written = fchmod(fd, mode) == 0 && write_all(fd, text);
  const int write_errno = errno;
  const bool closed = close(fd) == 0;
  std::signal(SIGXFSZ, previous);
  if (!written) errno = write_errno;
  if (!written || !closed) failed(temporary);
  if (rename(temporary.c_str(), target.c_str()) != 0) failed(temporary);
}

}  // namespace mssp
