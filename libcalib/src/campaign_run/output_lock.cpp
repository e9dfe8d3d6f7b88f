// OutputFolderLock (output_lock.hpp): flock(2) on DIR/.demcal.lock, the holder's pid written inside.
#include "output_lock.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <fmt/format.h>

namespace demcal::calib::campaign_run {

namespace {

/// The pid the holder wrote ("pid N"), or "" while it has not yet written it.
std::string holder_pid(int fd) {
  char buf[64] = {};
  const ssize_t n = pread(fd, buf, sizeof buf - 1, 0);
  if (n <= 0) return "";
  std::string s(buf, static_cast<std::size_t>(n));
  const auto p = s.find("pid ");
  if (p == std::string::npos) return "";
  const auto end = s.find_first_not_of("0123456789", p + 4);
  return s.substr(p + 4, end == std::string::npos ? std::string::npos : end - p - 4);
}

}  // namespace

OutputFolderLock::OutputFolderLock(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(fmt::format("{}: cannot create the folder: {}", dir, ec.message()));
  const std::string path = (std::filesystem::path(dir) / kFileName).string();
  // O_CLOEXEC: a LIGGGHTS child must not inherit (and so prolong) the lock.
  fd_ = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(fmt::format("{}: cannot open the lock file: {}", path, std::strerror(errno)));
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    const std::string pid = holder_pid(fd_);
    close(fd_);
    fd_ = -1;
    if (err != EWOULDBLOCK)
      throw std::runtime_error(fmt::format("{}: cannot lock the folder: {}", path, std::strerror(err)));
    throw std::invalid_argument(fmt::format(
        "{} is in use by another demcal calibrate{}: two runs into one folder would compute the same "
        "simulations twice; wait for it to finish, or stop it{} and run again with --resume",
        dir, pid.empty() ? "" : " (pid " + pid + ")", pid.empty() ? "" : " (kill " + pid + ")"));
  }
  const std::string text = fmt::format("pid {}\n", getpid());
  if (ftruncate(fd_, 0) != 0 || pwrite(fd_, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size())) {
    // The lock holds without the pid; a second run's message just will not name it.
  }
}

OutputFolderLock::~OutputFolderLock() {
  if (fd_ >= 0) close(fd_);  // closing the descriptor releases the flock
}

}  // namespace demcal::calib::campaign_run
