#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace fitgrasp {

/// A fixed set of worker threads with a bounded FIFO queue. Thread-safe. The destructor stops
/// accepting work, finishes what is queued and joins the workers. Not copyable or movable.
class ThreadPool {
 public:
  /// `threads` >= 1 workers; `max_queue` = tasks that may wait (0 = unbounded).
  explicit ThreadPool(int threads, size_t max_queue = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  /// Queues `task`; returns false (and drops it) when the queue is full or the pool stops.
  bool TrySubmit(std::function<void()> task);

  /// Runs `body(i)` for i in [0, n) on the pool and the calling thread, and returns when all
  /// are done. Safe to call from several threads at once; must not be called from a worker.
  void ParallelFor(int n, const std::function<void(int)>& body);

  int num_threads() const { return static_cast<int>(workers_.size()); }
  /// Tasks waiting (not running).
  size_t queued() const;

 private:
  void WorkerLoop();

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> queue_;
  size_t max_queue_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace fitgrasp
