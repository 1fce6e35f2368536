#pragma once
// The lock that keeps one process at a time on a session's folder. Two processes on one folder
// would both accept tells and interleave them in one journal, which then cannot be resumed. It is
// an advisory flock(2) on a file in the folder: the kernel releases it when its holder exits, even
// by SIGKILL, so a crashed session never blocks its own resume.
#include <filesystem>
#include <string>

namespace mlei::session {

class FolderLock {
 public:
  /// Takes the lock of `dir` (which must exist), writing this process's id into the lock file.
  /// Throws InputError naming the folder and the holder's pid when another holds it.
  explicit FolderLock(const std::filesystem::path& dir);
  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  /// Releases it (the file stays: removing it could let two processes lock two different files).
  ~FolderLock();

  static constexpr const char* kFileName = "session.lock";

 private:
  int fd_ = -1;
};

}  // namespace mlei::session
