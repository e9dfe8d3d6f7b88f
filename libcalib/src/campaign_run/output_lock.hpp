// One campaign run per output folder. Two runs resuming into one folder would each compute the
// same missing simulations (the store stays consistent, every write being a rename, but each run
// gets half the cores and neither's wall times mean anything), so the second is refused.
#pragma once

#include <string>

namespace demcal::calib::campaign_run {

/// Holds DIR/.demcal.lock under an exclusive flock(2) while it lives. The kernel drops the lock
/// when the process ends however it ends (kill -9 included), so a crash never leaves the folder
/// locked; the file itself stays, holding the pid of its last holder.
class OutputFolderLock {
 public:
  /// Creates DIR if needed and takes the lock. Throws std::invalid_argument naming the folder and
  /// the pid of the run that holds it, or naming the folder and why when it cannot be created (a
  /// file of that name or on its path, /proc) or its lock file cannot be created (bad input: exit
  /// code 2); std::runtime_error when the file system cannot lock.
  explicit OutputFolderLock(const std::string& dir);
  ~OutputFolderLock();
  OutputFolderLock(const OutputFolderLock&) = delete;
  OutputFolderLock& operator=(const OutputFolderLock&) = delete;

  /// The lock file's name inside the folder.
  static constexpr const char* kFileName = ".demcal.lock";

 private:
  int fd_ = -1;
};

}  // namespace demcal::calib::campaign_run
