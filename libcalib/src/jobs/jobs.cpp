// The job pool of jobs.hpp: a shared atomic counter hands out indices; each thread writes only its
// jobs' JobStatus slots, so the statuses need no lock. Progress runs under one mutex.
#include "demcal/calib/jobs.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

namespace demcal::calib {

int resolve_threads(int jobs, int count) {
  int n = jobs > 0 ? jobs : static_cast<int>(std::thread::hardware_concurrency());
  n = std::max(n, 1);
  if (count > 0) n = std::min(n, count);
  return n;
}

std::vector<JobStatus> run_jobs(int count, int threads, const std::function<void(int)>& job,
                                const std::function<void(const JobProgress&)>& progress) {
  std::vector<JobStatus> status(static_cast<std::size_t>(std::max(count, 0)));
  if (count <= 0) return status;
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const int n_threads = resolve_threads(threads, count);
  std::atomic<int> next{0};
  std::mutex mutex;
  JobProgress p;
  p.total = count;
  if (progress) progress(p);

  auto worker = [&] {
    for (int i = next.fetch_add(1); i < count; i = next.fetch_add(1)) {
      const auto t0 = clock::now();
      JobStatus& s = status[static_cast<std::size_t>(i)];
      try {
        job(i);
        s.ok = true;
      } catch (const std::exception& e) {
        s.failure = e.what();
      } catch (...) {
        s.failure = "unknown exception";
      }
      s.wall_time = std::chrono::duration<double>(clock::now() - t0).count();
      std::lock_guard<std::mutex> lock(mutex);
      ++p.done;
      if (!s.ok) ++p.failed;
      p.elapsed = std::chrono::duration<double>(clock::now() - start).count();
      // The mean rate so far (done / elapsed) already includes the parallelism.
      const int left = p.total - p.done;
      p.estimated_remaining = left > 0 ? p.elapsed / p.done * left : 0.0;
      if (progress) progress(p);
    }
  };
  if (n_threads == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(n_threads));
    for (int t = 0; t < n_threads; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  return status;
}

}  // namespace demcal::calib
