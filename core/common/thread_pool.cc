#include "core/common/thread_pool.h"

#include <algorithm>
#include <atomic>
#include <memory>

namespace fitgrasp {

ThreadPool::ThreadPool(int threads, size_t max_queue) : max_queue_(max_queue) {
  const int n = std::max(1, threads);
  workers_.reserve(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) workers_.emplace_back([this] { WorkerLoop(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

bool ThreadPool::TrySubmit(std::function<void()> task) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_ || (max_queue_ > 0 && queue_.size() >= max_queue_)) return false;
    queue_.push_back(std::move(task));
  }
  wake_.notify_one();
  return true;
}

size_t ThreadPool::queued() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return queue_.size();
}

void ThreadPool::WorkerLoop() {
  for (;;) {
    std::function<void()> task;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // Stopping and drained.
      task = std::move(queue_.front());
      queue_.pop_front();
    }
    task();
  }
}

void ThreadPool::ParallelFor(int n, const std::function<void(int)>& body) {
  if (n <= 0) return;
  // Shared state outlives this call if a helper task is still queued when we return: it then
  // finds no work left and only touches the shared block.
  struct State {
    std::atomic<int> next{0};
    std::atomic<int> done{0};
    int n = 0;
    const std::function<void(int)>* body = nullptr;
    std::mutex mutex;
    std::condition_variable finished;
  };
  auto state = std::make_shared<State>();
  state->n = n;
  state->body = &body;
  auto drain = [](const std::shared_ptr<State>& s) {
    for (int i = s->next.fetch_add(1); i < s->n; i = s->next.fetch_add(1)) {
      (*s->body)(i);
      if (s->done.fetch_add(1) + 1 == s->n) {
        std::lock_guard<std::mutex> lock(s->mutex);
        s->finished.notify_all();
      }
    }
  };
  const int helpers = std::min(num_threads(), n - 1);
  for (int h = 0; h < helpers; ++h) {
    if (!TrySubmit([state, drain] { drain(state); })) break;  // Full queue: we do more ourselves.
  }
  drain(state);
  std::unique_lock<std::mutex> lock(state->mutex);
  state->finished.wait(lock, [&] { return state->done.load() == n; });
}

}  // namespace fitgrasp
