#pragma once

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace lockstep::core {

/// A fixed set of worker threads that run the iterations of a loop (forEach). The calling
/// thread works too, as worker 0, so a pool of one thread starts none and runs everything in
/// order. Which worker runs which iteration is not fixed: callers make each iteration depend
/// only on its own data (and on per-worker scratch indexed by the worker number), and take
/// decisions after the loop in a fixed order. Lives as long as its owner; not copyable.
class ThreadPool {
 public:
  /// `threads` workers in all (the caller included); 0: one per hardware thread.
  explicit ThreadPool(std::size_t threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  /// Workers, the calling thread included (at least 1).
  [[nodiscard]] std::size_t size() const { return workers_.size() + 1; }

  /// Calls `body(i, worker)` for every i in [0, n), spread over the workers (worker < size()),
  /// and returns once all calls returned. Not reentrant: `body` must not call forEach.
  void forEach(std::size_t n, const std::function<void(std::size_t, std::size_t)>& body);

  /// The pool size `threads` stands for: itself, or the hardware threads when 0 (at least 1).
  static std::size_t resolve(std::size_t threads);

 private:
  void work(std::size_t worker);
  void drain(std::size_t worker);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t, std::size_t)>* body_ = nullptr;
  std::size_t n_ = 0, next_ = 0, running_ = 0;
  std::size_t generation_ = 0;  // one per forEach, so that workers wake once for each
  bool stop_ = false;
};

}  // namespace lockstep::core
