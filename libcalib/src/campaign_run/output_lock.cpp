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

/// Why `dir` cannot be an output folder, for a reader: the file that is in the way (DIR itself, or
/// a file on its path), else the system's reason.
std::string why_not_a_folder(const std::filesystem::path& dir, const std::error_code& ec) {
  for (std::filesystem::path p = dir; !p.empty(); p = p.parent_path()) {
    std::error_code e;
    if (std::filesystem::exists(p, e) && !std::filesystem::is_directory(p, e))
      return p == dir ? "it is a file, not a folder" : fmt::format("{} is a file, not a folder", p.string());
    if (p == p.parent_path()) break;
  }
  return ec.message();
}

}  // namespace

OutputFolderLock::OutputFolderLock(const std::string& dir) {
  // A folder that cannot be made or locked is a bad -o (exit code 2), named with the reason; nothing
  // is written then.
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!ec && !std::filesystem::is_directory(dir, ec) && !ec) ec = std::make_error_code(std::errc::not_a_directory);
  if (ec)
    throw std::invalid_argument(fmt::format("{}: cannot create the output folder: {}: choose another output folder",
                                            dir, why_not_a_folder(dir, ec)));
  const std::string path = (std::filesystem::path(dir) / kFileName).string();
  // O_CLOEXEC: a LIGGGHTS child must not inherit (and so prolong) the lock.
  fd_ = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw std::invalid_argument(fmt::format("{}: cannot write into the output folder (its lock file {}: {}): choose "
                                            "another output folder",
                                            dir, kFileName, std::strerror(errno)));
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
