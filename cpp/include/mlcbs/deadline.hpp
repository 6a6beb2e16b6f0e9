#pragma once
// The time budget shared by every part of a solve; long loops poll it.
#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>
#include <string>
#include <thread>

namespace mlcbs {

// Thrown from deep inside a search when the deadline has passed; caught by the solver's top level.
struct TimeLimitReached {};

// What a time limit counts. Wall: seconds of the steady clock (what a user waits). Cpu: CPU seconds of the
// whole process since the solve began, so that a run gets the same budget however loaded the machine is
// (experiments on shared machines; on an idle machine a single-threaded solve's two are the same).
enum class BudgetClock : unsigned char { Wall, Cpu };

// "wall" / "cpu" -> the clock; false for any other name (the front ends report it).
inline bool parse_budget_clock(const std::string& name, BudgetClock& out) {
  if (name == "wall") out = BudgetClock::Wall;
  else if (name == "cpu") out = BudgetClock::Cpu;
  else return false;
  return true;
}
inline const char* budget_clock_name(BudgetClock clock) { return clock == BudgetClock::Cpu ? "cpu" : "wall"; }

// The CPU time of the whole process (all threads), as a steady-clock time point: what the Cpu budget counts.
// A system call (the steady clock is served by the vDSO, some 50 times cheaper), so hot loops must not read it.
inline std::chrono::steady_clock::time_point process_cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return std::chrono::steady_clock::time_point(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::seconds(ts.tv_sec) + std::chrono::nanoseconds(ts.tv_nsec)));
}

inline double seconds_of(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(t.time_since_epoch()).count();
}

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;  // the wall clock
  explicit Deadline(double seconds, BudgetClock clock = BudgetClock::Wall)
      : clock_(clock),
        start_(now()),
        wall_start_(seconds_of(Clock::now())),
        end_(seconds >= 1e9 ? std::numeric_limits<double>::infinity() : start_ + seconds),
        next_cpu_read_(wall_start_) {}
  Deadline(const Deadline& other)
      : clock_(other.clock_), start_(other.start_), wall_start_(other.wall_start_), end_(other.end_),
        next_cpu_read_(other.next_cpu_read_.load(std::memory_order_relaxed)) {}
  Deadline& operator=(const Deadline&) = delete;

  // Polled in every long loop, by every thread of a solve. On the CPU clock it reads that clock only when the budget
  // left could be spent: the process's CPU time runs at most as many times as fast as the wall clock as there are
  // processors, so until the wall clock passes the last read plus left / processors the budget is not over. The
  // reads thin out to a few per halving of the budget left, and the deadline is never passed unseen.
  bool expired() const {
    if (clock_ == BudgetClock::Wall) return now() >= end_;
    const double wall = seconds_of(Clock::now());
    if (wall < next_cpu_read_.load(std::memory_order_relaxed)) return false;
    const double left = end_ - now();
    if (left <= 0) return true;
    next_cpu_read_.store(wall + left / processors(), std::memory_order_relaxed);
    return false;
  }
  void check() const {
    if (expired()) throw TimeLimitReached{};
  }
  // Seconds since the start, on the budget's clock (read now: not for hot loops).
  double elapsed() const { return now() - start_; }
  // Seconds since the start on the wall clock, whatever the budget's clock.
  double wall_elapsed() const { return seconds_of(Clock::now()) - wall_start_; }
  BudgetClock clock() const { return clock_; }

 private:
  double now() const { return clock_ == BudgetClock::Cpu ? seconds_of(process_cpu_now()) : seconds_of(Clock::now()); }
  static double processors() {
    static const double n = std::max(1u, std::thread::hardware_concurrency());
    return n;
  }

  BudgetClock clock_;
  double start_, wall_start_, end_;
  mutable std::atomic<double> next_cpu_read_;  // a wall-clock time: before it, the CPU budget cannot be over
};

}  // namespace mlcbs
