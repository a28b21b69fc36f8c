#include "io/output_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"
#include "io/atomic_file.h"

namespace pmvs {
namespace {

// The holder's pid as it wrote it, or "" (a holder that has not written it yet).
std::string ReadHolder(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string s = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "";
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s.find_first_not_of("0123456789") == std::string::npos ? s : "";
}

}  // namespace

OutputLock::OutputLock(const std::string& dir) {
  const std::string path = dir + "/.pmvs.lock";
  // O_RDWR, not O_RDONLY: on NFS flock is emulated with POSIX locks, which need a writable file.
  // A new lock is made with O_EXCL; one left by an earlier process is opened again. Neither
  // follows a link, and only a plain file with one name is used (OpenOutputFile): a lock planted
  // as a link to another file is refused, and that file is not touched.
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd_ < 0 && errno == EEXIST) {
    fd_ = OpenOutputFile(path, O_RDWR, /*truncate=*/false, "the output folder's lock");
  } else if (fd_ < 0) {
    throw InputError(path + ": cannot create the output folder's lock: " + std::strerror(errno));
  }
  while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EINTR) continue;
    const int err = errno;
    const std::string holder = err == EWOULDBLOCK ? ReadHolder(fd_) : "";
    ::close(fd_);
    fd_ = -1;
    if (err != EWOULDBLOCK)
      throw InputError(path + ": cannot lock the output folder: " + std::strerror(err));
    throw InputError(dir + ": output folder is in use by another pmvs process" +
                     (holder.empty() ? std::string() : " (pid " + holder + ")") +
                     "; wait for it to finish or choose another --out");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  // The pid only improves the message of a second process: a full disk must not stop the run.
  if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    (void)::ftruncate(fd_, 0);
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace pmvs
