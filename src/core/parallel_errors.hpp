#pragma once
// Exceptions inside OpenMP regions: an exception that leaves a parallel region
// calls std::terminate, so a NumericalError thrown deep in a kernel (a singular
// pivot, an inadmissible state) would kill the program instead of reaching the
// solver that reports it and restores the last good state. Wrap the loop body
// in run(); call rethrow() after the region.

#include <atomic>
#include <exception>
#include <mutex>

namespace fsi {

class ParallelErrors {
 public:
  /// Runs f; the first exception thrown by any thread is kept, later ones dropped.
  template <typename F>
  void run(F&& f) noexcept {
    if (failed_.load(std::memory_order_relaxed)) return;  // only skips work once a failure is known
    try {
      f();
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!first_) first_ = std::current_exception();
      failed_.store(true, std::memory_order_relaxed);
    }
  }
  /// Rethrows the kept exception, if any (call outside the parallel region).
  void rethrow() const {
    if (first_) std::rethrow_exception(first_);
  }

 private:
  std::exception_ptr first_;
  std::mutex mutex_;
  std::atomic<bool> failed_{false};  // read by every thread: a plain bool would be a data race
};

}  // namespace fsi
