// A long job's progress on standard error, so that no command is silent for long: on a terminal
// one line rewritten in place, else a line every ANIMAT_PROGRESS_SECONDS seconds (default 10; 0:
// at every step), as in a batch job's log. A job done sooner prints nothing; standard output and
// every result are untouched. add() may be called from any thread.
#pragma once

#include <atomic>
#include <chrono>
#include <mutex>
#include <string>

namespace animat {

// Seconds as H:MM:SS.
std::string clock_text(double seconds);

class Progress {
 public:
  // "animat: WHAT: DONE of TOTAL UNIT (elapsed, ETA ...)"; total 0: not known ahead.
  Progress(std::string what, long long total, std::string unit);
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  // The last count, where a line was printed before (a terminal's line is ended).
  ~Progress();
  void add(long long n = 1);

 private:
  void print(bool last);
  using Clock = std::chrono::steady_clock;
  const std::string what_, unit_;
  const long long total_;
  const bool tty_;
  const double interval_;  // seconds between lines
  const Clock::time_point begin_ = Clock::now();
  std::atomic<long long> done_{0};
  std::mutex mutex_;  // over the fields below and the printing
  Clock::time_point last_ = begin_;
  bool printed_ = false;
};

}  // namespace animat
