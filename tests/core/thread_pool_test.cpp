#include "core/base/thread_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

namespace lockstep::core {
namespace {

TEST(ThreadPool, RunsEveryIterationExactlyOnceOnAKnownWorker) {
  ThreadPool pool(4);
  ASSERT_EQ(pool.size(), 4u);
  for (std::size_t n : {0u, 1u, 3u, 257u}) {
    std::vector<std::atomic<int>> runs(n);
    std::atomic<bool> badWorker{false};
    pool.forEach(n, [&](std::size_t i, std::size_t worker) {
      runs[i].fetch_add(1);
      if (worker >= pool.size()) badWorker = true;
    });
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(runs[i].load(), 1) << "iteration " << i;
    EXPECT_FALSE(badWorker.load());
  }
}

TEST(ThreadPool, OneThreadRunsTheLoopInOrderOnTheCaller) {
  ThreadPool pool(1);
  std::vector<std::size_t> order;
  const std::thread::id caller = std::this_thread::get_id();
  bool elsewhere = false;
  pool.forEach(5, [&](std::size_t i, std::size_t worker) {
    order.push_back(i);
    if (worker != 0 || std::this_thread::get_id() != caller) elsewhere = true;
  });
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_FALSE(elsewhere);
}

TEST(ThreadPool, ZeroThreadsMeansOnePerHardwareThread) {
  EXPECT_GE(ThreadPool::resolve(0), 1u);
  EXPECT_EQ(ThreadPool::resolve(3), 3u);
}

}  // namespace
}  // namespace lockstep::core
