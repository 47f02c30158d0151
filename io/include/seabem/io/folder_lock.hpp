// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// One run per output folder: OUTD/seabem.lock, held (flock) by the run writing into the folder and
/// naming it (pid, host, start time, command). The kernel drops the flock when its process ends,
/// however it ends, so a lock file left by a dead process is recognised as stale and taken over.
#include <filesystem>
#include <string>
#include <vector>

namespace seabem::io {

/// The lock file's name in the folder it guards.
inline constexpr const char* kLockFileName = "seabem.lock";

class FolderLock {
 public:
  /// Creates dir when needed and takes its lock; `command` says what holds it (e.g. "seabem run
  /// ship.deck"). Throws seabem::InputError naming the lock file and the holder's pid, host, start
  /// time and command when another process holds it (another run, or this process already), and
  /// seabem::Error when the lock file cannot be created. A stale lock is taken over with a warning
  /// (warnings()).
  FolderLock(const std::filesystem::path& dir, const std::string& command);
  /// release().
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  /// Removes the lock file and lets it go; removes the folder too when this lock created it and it
  /// is still empty. Idempotent.
  void release();
  const std::filesystem::path& path() const { return path_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  std::filesystem::path dir_, path_;
  int fd_ = -1;
  bool created_dir_ = false;
  std::vector<std::string> warnings_;
};

/// The holder a lock file names ("pid 123, host h, started T, command C"), or "" when it is empty.
std::string describe_lock_holder(const std::string& lock_file_text);

}  // namespace seabem::io
