#pragma once
// The time budget shared by every part of a solve; long loops poll it.
#include <time.h>

#include <chrono>
#include <limits>
#include <string>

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

// The CPU time of the whole process (all threads), as a steady-clock time point: what the Cpu budget counts, and the
// clock of the runtime split under it (profiler.hpp).
inline std::chrono::steady_clock::time_point process_cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return std::chrono::steady_clock::time_point(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::seconds(ts.tv_sec) + std::chrono::nanoseconds(ts.tv_nsec)));
}

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;  // the wall clock
  explicit Deadline(double seconds, BudgetClock clock = BudgetClock::Wall)
      : clock_(clock), start_(now()), end_(seconds >= 1e9 ? std::numeric_limits<double>::infinity() : start_ + seconds) {}

  bool expired() const { return now() >= end_; }
  void check() const {
    if (expired()) throw TimeLimitReached{};
  }
  // Seconds since the start, on the budget's clock.
  double elapsed() const { return now() - start_; }
  BudgetClock clock() const { return clock_; }

 private:
  double now() const {
    const Clock::time_point t = clock_ == BudgetClock::Cpu ? process_cpu_now() : Clock::now();
    return std::chrono::duration<double>(t.time_since_epoch()).count();
  }

  BudgetClock clock_;
  double start_, end_;
};

}  // namespace mlcbs
