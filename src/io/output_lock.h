// One pmvs process per output folder: two runs (or campaigns) writing into the same folder would
// mix their rows in one log.csv under one of their summaries. The lock is flock(2) on
// DIR/.pmvs.lock, held while the object lives; the kernel drops it when the process ends, however
// it ends, so a killed run never leaves a folder locked. The file stays (removing it would race
// with a process about to lock it) and holds the pid of the last process that locked the folder.
#pragma once
#include <string>

namespace pmvs {

class OutputLock {
 public:
  // Locks the folder, which must exist. Throws InputError "DIR: output folder is in use by
  // another pmvs process (pid N)" when another process holds it, or naming the lock file when it
  // cannot be created.
  explicit OutputLock(const std::string& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace pmvs
