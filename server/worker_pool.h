// The oneTBB pool that runs every stream's per-frame work, so that gRPC reactions only hand
// frames over and return, never solve. Tasks are enqueued (fire and forget: a reaction never
// waits for a slot) into an arena with no slot reserved for a master thread, so all
// `threads` workers serve the queue. Wait() blocks until every submitted task has run.
#pragma once

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>

#include <tbb/global_control.h>
#include <tbb/task_arena.h>

namespace aura::server {

class WorkerPool {
 public:
  // threads <= 0: one per hardware thread.
  explicit WorkerPool(int threads);
  ~WorkerPool();  // waits for outstanding tasks
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  void Submit(std::function<void()> task);
  void Wait();
  int threads() const { return threads_; }

 private:
  int threads_;
  // TBB's default allows hardware_concurrency - 1 workers in total; raise it so the arena
  // really gets `threads` of them even when nobody joins it as a master.
  std::unique_ptr<tbb::global_control> parallelism_;
  tbb::task_arena arena_;
  std::mutex mu_;
  std::condition_variable idle_;
  int outstanding_ = 0;
};

}  // namespace aura::server
