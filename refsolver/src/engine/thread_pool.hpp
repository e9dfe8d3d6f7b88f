// A tiny fork-join pool for the contact loop: parallel_for splits [0, n) into one contiguous
// chunk per thread and returns when all are done. Chunks only write their own slots, so the
// result does not depend on the thread count or on scheduling.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace demcal::refsolver {

class ThreadPool {
 public:
  /// threads >= 1; threads - 1 workers are started (the caller runs the first chunk).
  explicit ThreadPool(int threads = 1);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  /// Call body(begin, end) on disjoint chunks covering [0, n), in parallel; blocks until done.
  /// Exceptions thrown by body are rethrown here (the first one).
  void parallel_for(std::size_t n, const std::function<void(std::size_t, std::size_t)>& body);

 private:
  void worker(int index);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(std::size_t, std::size_t)>* body_ = nullptr;
  std::size_t n_ = 0;
  long generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace demcal::refsolver
