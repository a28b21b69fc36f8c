#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/error.h"

namespace pmvs {
namespace {

namespace fs = std::filesystem;

std::string TempName(const fs::path& target) {
  static std::atomic<int> counter{0};
  return (target.parent_path() / ("." + target.filename().string() + ".tmp." +
                                  std::to_string(getpid()) + "." + std::to_string(counter++)))
      .string();
}

// Writes all of `bytes` to fd, retrying short writes and EINTR; false (errno set) on failure.
bool WriteAll(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

}  // namespace

void WriteFileAtomic(const std::string& path, std::string_view bytes) {
  const fs::path target = fs::absolute(path);
  const std::string temp = TempName(target);
  RefuseLink(path);
  int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(path + ": cannot create file: " + std::strerror(errno));
  bool ok = WriteAll(fd, bytes) && ::fsync(fd) == 0;
  int err = errno;
  if (::close(fd) != 0 && ok) {
    ok = false;
    err = errno;
  }
  if (ok && ::rename(temp.c_str(), target.c_str()) != 0) {
    ok = false;
    err = errno;
  }
  if (!ok) {
    ::unlink(temp.c_str());
    throw InputError(path + ": cannot write file: " + std::strerror(err));
  }
  // Make the rename itself durable; failing here loses nothing already written, so ignore it.
  int dir = ::open(target.parent_path().c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

void CheckWritableDir(const std::string& path) {
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) throw InputError(path + ": cannot create output folder: " + ec.message());
  if (!fs::is_directory(path, ec)) throw InputError(path + ": not a folder");
  // access(W_OK) says yes to root on a read-only filesystem; creating a file is the real test.
  std::string probe = (fs::path(path) / ".pmvs_write_probe_XXXXXX").string();
  int fd = ::mkstemp(probe.data());
  if (fd < 0) throw InputError(path + ": output folder is not writable: " + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

void RefuseLink(const std::string& path) {
  struct stat st;
  if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) {
    throw InputError(path +
                     ": is a symbolic link; pmvs writes no file through a link inside an output "
                     "folder (remove it, or choose another --out)");
  }
}

void CheckOwnDir(const std::string& path) {
  RefuseLink(path);
  CheckWritableDir(path);
  RefuseLink(path);  // made a link between the two checks: still refused
}

void RefuseLinksIn(const std::string& dir) {
  std::error_code ec;
  if (fs::is_symlink(dir, ec)) RefuseLink(dir);
  if (!fs::is_directory(dir, ec)) return;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_symlink(ec)) RefuseLink(it->path().string());
  }
}

int OpenOutputFile(const std::string& path, int flags, bool truncate, const std::string& what) {
  const int access = (flags & O_RDWR) ? 0 : O_WRONLY;
  // O_NONBLOCK: a FIFO planted at the path fails at once (ENXIO) instead of waiting for a reader.
  const int fd = ::open(path.c_str(),
                        access | flags | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (errno == ELOOP) RefuseLink(path);
    throw InputError(path + ": cannot create " + what + ": " + std::strerror(errno));
  }
  struct stat st;
  std::string why;
  if (::fstat(fd, &st) != 0) {
    why = std::string("cannot stat: ") + std::strerror(errno);
  } else if (!S_ISREG(st.st_mode)) {
    why = "is not a regular file";
  } else if (st.st_nlink > 1) {
    why = "has another hard link; pmvs writes no file that is also elsewhere";
  } else if (::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK) != 0) {
    why = std::string("cannot set blocking: ") + std::strerror(errno);
  } else if (truncate && ::ftruncate(fd, 0) != 0) {
    why = std::string("cannot empty it: ") + std::strerror(errno);
  }
  if (!why.empty()) {
    ::close(fd);
    throw InputError(path + ": cannot use as " + what + ": " + why);
  }
  return fd;
}

}  // namespace pmvs
