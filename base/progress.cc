#include "base/progress.h"

#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string_view>
#include <system_error>

#include <fmt/format.h>

namespace animat {

std::string clock_text(double seconds) {
  const long s = static_cast<long>(seconds);
  return fmt::format("{}:{:02d}:{:02d}", s / 3600, static_cast<int>(s / 60 % 60),
                     static_cast<int>(s % 60));
}

namespace {

// A terminal's line is redrawn a few times a second; a log gets a line every few seconds.
double interval(bool tty) {
  constexpr double kLogSeconds = 10;
  if (tty) return 0.25;
  static const double seconds = [] {
    const char* v = std::getenv("ANIMAT_PROGRESS_SECONDS");
    if (!v || !*v) return kLogSeconds;
    const std::string_view text(v);
    double s = -1;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), s);
    if (ec == std::errc() && end == text.data() + text.size() && s >= 0 && s <= 1e9) return s;
    std::fprintf(stderr,
                 "animat: note: ANIMAT_PROGRESS_SECONDS=%s is not a number of seconds from 0 to "
                 "1e9; ignored\n",
                 v);
    return kLogSeconds;
  }();
  return seconds;
}

}  // namespace

Progress::Progress(std::string what, long long total, std::string unit)
    : what_(std::move(what)),
      unit_(std::move(unit)),
      total_(total),
      tty_(::isatty(STDERR_FILENO) == 1),
      interval_(interval(tty_)) {}

Progress::~Progress() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (printed_) print(true);
}

void Progress::add(long long n) {
  // The last step is said by the destructor, once.
  if ((done_ += n) == total_) return;
  const Clock::time_point now = Clock::now();
  const std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  // Another thread printing now says as much.
  if (!lock.owns_lock() || std::chrono::duration<double>(now - last_).count() < interval_) return;
  last_ = now;
  print(false);
}

void Progress::print(bool last) {
  printed_ = true;
  const long long done = done_;
  const double t = std::chrono::duration<double>(Clock::now() - begin_).count();
  std::string line = fmt::format("animat: {}: {}", what_, done);
  if (total_ > 0) line += fmt::format(" of {}", total_);
  line += fmt::format(" {} ({}", unit_, clock_text(t));
  if (!last && total_ > 0 && done > 0 && done < total_)
    line += ", ETA " + clock_text(t * static_cast<double>(total_ - done) / done);
  line += !last ? ")" : std::uncaught_exceptions() ? ", stopped)" : ", done)";
  if (tty_)
    std::fprintf(stderr, "\r%-78s%s", line.c_str(), last ? "\n" : "");
  else
    std::fprintf(stderr, "%s\n", line.c_str());
  std::fflush(stderr);
}

}  // namespace animat
