// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/io/folder_lock.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <sstream>

#include "seabem/error.hpp"

namespace seabem::io {
namespace {

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string read_fd(int fd) {
  std::string text;
  char buf[4096];
  ::lseek(fd, 0, SEEK_SET);
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(n));
  return text;
}

void write_fd(int fd, const std::string& text, const std::filesystem::path& path) {
  if (::ftruncate(fd, 0) != 0 || ::lseek(fd, 0, SEEK_SET) != 0 ||
      ::write(fd, text.data(), text.size()) != static_cast<ssize_t>(text.size()))
    throw Error(fmt::format("cannot write the lock file {}: {}", path.string(), std::strerror(errno)));
}

/// The path still names the file open on fd (no one removed it between the open and the flock).
bool same_file(int fd, const std::filesystem::path& path) {
  struct stat a {
  }, b{};
  return ::fstat(fd, &a) == 0 && ::stat(path.c_str(), &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

}  // namespace

std::string describe_lock_holder(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    const auto space = line.find(' ');
    if (space == std::string::npos) continue;
    out += (out.empty() ? "" : ", ") + line.substr(0, space) + " " + line.substr(space + 1);
  }
  return out;
}

FolderLock::FolderLock(const std::filesystem::path& dir, const std::string& command)
    : dir_(dir), path_(dir / kLockFileName) {
  std::error_code ec;
  created_dir_ = std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(fmt::format("cannot create the output folder {}: {}", dir.string(), ec.message()));
  for (int attempt = 0; attempt < 10; ++attempt) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw Error(fmt::format("cannot create the lock file {}: {}", path_.string(), std::strerror(errno)));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      const std::string holder = describe_lock_holder(read_fd(fd_));
      ::close(fd_);
      fd_ = -1;
      if (err != EWOULDBLOCK) throw Error(fmt::format("cannot lock {}: {}", path_.string(), std::strerror(err)));
      throw InputError(path_.string(),
                       fmt::format("another seabem process ({}) is writing into {}; wait for it to finish or give "
                                   "another output folder (OUTD)",
                                   holder.empty() ? "starting up" : holder, dir.string()));
    }
    if (same_file(fd_, path_)) break;
    ::close(fd_);  // the holder removed the file as we opened it: start again on the new one
    fd_ = -1;
  }
  if (fd_ < 0) throw Error("cannot lock " + path_.string() + ": it keeps being replaced");
  const std::string stale = describe_lock_holder(read_fd(fd_));
  if (!stale.empty())
    warnings_.push_back(
        fmt::format("{}: took over the lock of a seabem process that no longer runs ({})", path_.string(), stale));
  write_fd(fd_, fmt::format("pid {}\nhost {}\nstarted {}\ncommand {}\n", ::getpid(), host_name(), utc_now(), command),
           path_);
}

FolderLock::~FolderLock() { release(); }

void FolderLock::release() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // before the unlock: whoever takes the lock next finds a fresh file
  ::close(fd_);
  fd_ = -1;
  std::error_code ec;
  if (created_dir_ && std::filesystem::is_empty(dir_, ec)) std::filesystem::remove(dir_, ec);
}

}  // namespace seabem::io
