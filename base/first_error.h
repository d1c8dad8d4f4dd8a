// The first exception thrown by the iterations of a parallel (OpenMP) loop, kept to be rethrown
// after the loop: an exception that leaves an OpenMP region ends the process (std::terminate)
// instead of reaching the user as one line.
#pragma once

#include <atomic>
#include <exception>
#include <mutex>

namespace animat {

class FirstError {
 public:
  // Runs f() unless an earlier call failed (the work left is not worth doing then); an
  // exception is kept, the first one only, instead of leaving.
  template <typename F>
  void run(F&& f) noexcept {
    if (failed()) return;
    try {
      f();
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!first_) first_ = std::current_exception();
      failed_.store(true, std::memory_order_release);
    }
  }
  bool failed() const { return failed_.load(std::memory_order_acquire); }
  // After the parallel region: the kept exception, if any, goes on from here.
  void rethrow() const {
    if (first_) std::rethrow_exception(first_);
  }

 private:
  std::mutex mutex_;
  std::exception_ptr first_;
  std::atomic<bool> failed_{false};
};

}  // namespace animat
