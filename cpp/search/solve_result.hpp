#pragma once
// What a search ends with: its status, the solution when optimal, its bound and its counters.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/solution.hpp"

namespace mlcbs {

enum class Status { Optimal, Timeout, NodeLimit, MemoryLimit, NoSolution };
// "optimal", "timeout", "node_limit", "memory_limit", "no_solution"
const char* status_name(Status status);

struct SolverStats {
  int root_cost = -1;  // sum of individually cost-minimal paths (-1 if the root was not built)
  int root_h = 0;
  std::uint64_t hl_expanded = 0, hl_generated = 0;
  std::uint64_t ll_calls = 0, ll_expanded = 0, ll_generated = 0;
  std::uint64_t pair_searches = 0, pair_memo_hits = 0, pair_parent_reuses = 0;
  std::uint64_t mdd_builds = 0, mdd_hits = 0, bypasses = 0;
  double runtime_s = 0;       // total time, on the options' clock (wall unless clock = cpu)
  // The runtime split, in seconds on the options' clock, each exclusive of the others (profiler.hpp): their sum
  // never exceeds runtime_s, and the rest is "other" (node bookkeeping, goal tests, bypass).
  double low_level_s = 0;     // space-time A* of the main search
  double heuristic_s = 0;     // CG/DG/WDG and the cluster bound, with their sub-searches and the MDDs they need
  double conflicts_s = 0;     // conflict detection, classification (with its MDDs) and selection, features included
  double oracle_s = 0;        // lookahead oracles and recording: building and evaluating the children of every
                              // candidate, with the low-level, heuristic and conflict work that takes
  double peak_rss_mb = 0;     // of the whole process, at the end of the solve
  // Name/value pairs, in the order of the stats CSV (after the run columns).
  std::vector<std::pair<std::string, double>> named() const;
};

struct SolveResult {
  Status status = Status::Timeout;
  int cost = -1;         // sum of costs when status is Optimal, else -1
  int lower_bound = 0;   // proven lower bound on the optimal cost (= cost when Optimal)
  std::vector<Path> paths;
  SolverStats stats;
};

}  // namespace mlcbs
