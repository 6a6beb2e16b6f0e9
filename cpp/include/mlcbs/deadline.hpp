#pragma once
// Wall-clock (steady clock) budget shared by every part of a solve; long loops poll it.
#include <chrono>
#include <limits>

namespace mlcbs {

// Thrown from deep inside a search when the deadline has passed; caught by the solver's top level.
struct TimeLimitReached {};

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  explicit Deadline(double seconds)
      : start_(Clock::now()),
        end_(seconds >= 1e9 ? Clock::time_point::max()
                            : start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds))) {}

  bool expired() const { return Clock::now() >= end_; }
  void check() const {
    if (expired()) throw TimeLimitReached{};
  }
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  Clock::time_point start_, end_;
};

// Adds the wall time of a scope to an accumulator (the runtime split in the statistics).
class ScopedTimer {
 public:
  explicit ScopedTimer(double& total) : total_(total), start_(Deadline::Clock::now()) {}
  ~ScopedTimer() { total_ += std::chrono::duration<double>(Deadline::Clock::now() - start_).count(); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double& total_;
  Deadline::Clock::time_point start_;
};

}  // namespace mlcbs
