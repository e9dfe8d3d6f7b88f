// A pool for independent jobs: N jobs on K threads, results in index order, failures per job.
//
// Calibration runs many independent simulations (repeats, sweep points); each is single-threaded
// and deterministic, so running them side by side changes nothing but the wall time.
//
//   std::vector<calib::JobStatus> st = calib::run_jobs(10, 0, [&](int i) { results[i] = simulate(i); },
//                                                      [](const calib::JobProgress& p) { ... });
//   // st[i].ok, st[i].failure ("what()" of the exception job i threw), st[i].wall_time
//
// The job writes its own result into storage the caller indexes by i (results[i] above); the pool
// neither copies nor orders results, so the order is the index order whatever thread ran a job.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "demcal/calib/virtual_test.hpp"  // JobProgress

namespace demcal::calib {

/// What became of one job.
struct JobStatus {
  bool ok = false;
  std::string failure;   ///< the exception's what() (or "unknown exception") when !ok
  double wall_time = 0;  ///< s, of this job
};

/// Threads a request for `jobs` threads means: jobs > 0 as given, 0 = the hardware's count (at
/// least 1); never more than `count` (the number of jobs, when > 0).
int resolve_threads(int jobs, int count);

/// Run job(0) ... job(count - 1) on resolve_threads(threads, count) threads. Jobs are taken in
/// index order; an exception thrown by a job is caught and recorded in its JobStatus, and the
/// other jobs go on. `progress` (may be empty) is called once before the first job (done = 0) and
/// after each job finishes, never concurrently (under the pool's lock), with the counts, the
/// elapsed wall time and an estimate of the remaining time (elapsed / done * (total - done): the
/// mean rate so far; 0 when all are done). Returns one JobStatus per index.
/// count <= 0 returns an empty vector without calling anything.
std::vector<JobStatus> run_jobs(int count, int threads, const std::function<void(int)>& job,
                                const std::function<void(const JobProgress&)>& progress = {});

}  // namespace demcal::calib
