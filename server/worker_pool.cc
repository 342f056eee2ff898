#include "server/worker_pool.h"

#include <thread>

namespace aura::server {
namespace {
int Resolve(int threads) {
  if (threads > 0) return threads;
  return std::max(1u, std::thread::hardware_concurrency());
}
}  // namespace

WorkerPool::WorkerPool(int threads)
    : threads_(Resolve(threads)),
      parallelism_(std::make_unique<tbb::global_control>(
          tbb::global_control::max_allowed_parallelism,
          std::max<size_t>(threads_ + 1,
                           tbb::global_control::active_value(
                               tbb::global_control::max_allowed_parallelism)))),
      arena_(threads_, /*reserved_for_masters=*/0) {}

WorkerPool::~WorkerPool() { Wait(); }

void WorkerPool::Submit(std::function<void()> task) {
  {
    std::lock_guard lock(mu_);
    ++outstanding_;
  }
  arena_.enqueue([this, task = std::move(task)] {
    task();
    std::lock_guard lock(mu_);
    if (--outstanding_ == 0) idle_.notify_all();
  });
}

void WorkerPool::Wait() {
  std::unique_lock lock(mu_);
  idle_.wait(lock, [this] { return outstanding_ == 0; });
}

}  // namespace aura::server
