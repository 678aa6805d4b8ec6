#pragma once
// An exclusive lock on a directory for as long as this object lives (flock on DIR/lock, which
// also records the holder's process id). The kernel drops the lock when the holder exits, however
// it exits, so a killed run never leaves its directory locked.
#include <filesystem>
#include <string>

namespace ogmp {

class DirLock {
 public:
  // Throws ogmp::Error naming the directory and the holder's pid when another process holds it.
  // `what` says what the lock is for, in the message ("train in").
  DirLock(const std::filesystem::path& dir, const std::string& what);
  ~DirLock();
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace ogmp
