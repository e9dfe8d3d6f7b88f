// Progress of a batch of jobs on stderr, shared by every command that runs several simulations.
#pragma once

#include <cstdio>
#include <string>

#include "demcal/calib/virtual_test.hpp"  // JobProgress

namespace demcal::cli {

/// Shows calib::JobProgress on stderr: on a terminal a one-line bar redrawn in place
/// ("[#####     ] 5/10 done, 1 failed, 12 s elapsed, 12 s left"), otherwise one plain line per
/// second at most (so logs of CI runs show progress too). Silent when `enabled` is false, for a
/// batch of one job, and during the first second (a batch that quick needs no progress).
class JobProgressBar {
 public:
  /// `label` starts each line, e.g. "drop". `out` is stderr but in tests.
  explicit JobProgressBar(std::string label, bool enabled = true, std::FILE* out = stderr);
  /// Call with every progress report (from run_jobs' callback; never concurrently). Reports may
  /// come from several batches in turn (a stage's rounds of repeats): each starts its clock at 0.
  void update(const calib::JobProgress& p);
  /// Ends the bar's line on a terminal.
  void finish();

 private:
  std::string label_;
  bool enabled_;
  std::FILE* out_;
  bool tty_;
  bool shown_ = false;
  double last_line_ = -1e300;  // s, elapsed at the last plain line
};

}  // namespace demcal::cli
