// A fixed set of worker threads that run one indexed job at a time (the MPC's rollouts).
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace replan {

class ThreadPool {
 public:
  // `num_threads` workers including the calling thread (1 = run inline).
  explicit ThreadPool(int num_threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  // Calls job(index, worker) for index in [0, count), spread over the workers; returns when
  // all are done. `worker` is in [0, num_threads) and identifies per-thread scratch memory.
  void ParallelFor(int count, const std::function<void(int index, int worker)>& job);
  int num_threads() const { return static_cast<int>(threads_.size()) + 1; }

 private:
  void WorkerLoop(int worker);
  void RunJobs(int worker);

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int, int)>* job_ = nullptr;
  int count_ = 0;
  std::atomic<int> next_{0};
  int busy_ = 0;
  long generation_ = 0;
  bool stop_ = false;
};

}  // namespace replan
