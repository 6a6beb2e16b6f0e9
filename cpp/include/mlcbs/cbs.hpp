#pragma once
// The high-level search: best-first on the constraint tree, ties toward fewer conflicts.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "mlcbs/instance.hpp"
#include "mlcbs/solution.hpp"

namespace mlcbs {

enum class Status { Optimal, Timeout, NodeLimit, MemoryLimit, NoSolution };
// "optimal", "timeout", "node_limit", "memory_limit", "no_solution"
const char* status_name(Status status);

struct SolverOptions {
  double time_limit_s = 60.0;     // wall clock, covers everything the solver does
  std::uint64_t node_limit = 0;   // CT nodes expanded; 0 = unlimited
  std::uint64_t seed = 0;         // the only source of randomness (tie-breaking)
  std::string selector = "earliest";
};

struct SolverStats {
  int root_cost = -1;  // sum of individually cost-minimal paths (-1 if the root was not built)
  std::uint64_t hl_expanded = 0, hl_generated = 0;
  std::uint64_t ll_calls = 0, ll_expanded = 0, ll_generated = 0;
  double runtime_s = 0;       // total wall time
  double low_level_s = 0;     // space-time A*
  double conflicts_s = 0;     // conflict detection and selection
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

// Solves optimally (sum of costs) within the limits. Deterministic for given inputs and options; the time
// limit alone can change where an unsolved run stops. Throws InputError for bad options.
SolveResult solve(const Instance& instance, const SolverOptions& options);

}  // namespace mlcbs
