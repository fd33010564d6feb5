#include "core/base/thread_pool.hpp"

#include <cassert>

namespace lockstep::core {

std::size_t ThreadPool::resolve(std::size_t threads) {
  if (threads != 0) return threads;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : hw;
}

ThreadPool::ThreadPool(std::size_t threads) {
  const std::size_t n = resolve(threads);
  workers_.reserve(n - 1);
  for (std::size_t w = 1; w < n; ++w) workers_.emplace_back([this, w] { work(w); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::forEach(std::size_t n, const std::function<void(std::size_t, std::size_t)>& body) {
  if (workers_.empty() || n <= 1) {
    for (std::size_t i = 0; i < n; ++i) body(i, 0);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    assert(body_ == nullptr && "forEach is not reentrant");
    body_ = &body;
    n_ = n;
    next_ = 0;
    running_ = workers_.size() + 1;
    ++generation_;
  }
  wake_.notify_all();
  drain(0);
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return running_ == 0; });
  body_ = nullptr;
}

// Takes iterations until none is left, then reports this worker done.
void ThreadPool::drain(std::size_t worker) {
  std::unique_lock lock(mutex_);
  const auto* body = body_;
  while (next_ < n_) {
    const std::size_t i = next_++;
    lock.unlock();
    (*body)(i, worker);
    lock.lock();
  }
  if (--running_ == 0) done_.notify_all();
}

void ThreadPool::work(std::size_t worker) {
  std::size_t seen = 0;
  while (true) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    drain(worker);
  }
}

}  // namespace lockstep::core
