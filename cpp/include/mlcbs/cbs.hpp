#pragma once
// The high-level search (CBS / ICBS / CBSH / CBSH2): best-first on the constraint tree, FOCAL (w = 1) tie
// breaking toward fewer conflicts, MDD-based conflict classification, CG/DG/WDG heuristics, bypass.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "mlcbs/conflict_selector.hpp"
#include "mlcbs/deadline.hpp"
#include "mlcbs/heuristic.hpp"
#include "mlcbs/instance.hpp"
#include "mlcbs/solution.hpp"

namespace mlcbs {

enum class Status { Optimal, Timeout, NodeLimit, MemoryLimit, NoSolution };
// "optimal", "timeout", "node_limit", "memory_limit", "no_solution"
const char* status_name(Status status);

struct SolverOptions {
  double time_limit_s = 60.0;     // covers everything the solver does, counted on `clock`
  BudgetClock clock = BudgetClock::Wall;  // wall seconds, or the process's CPU seconds (deadline.hpp); the
                                          // stats' runtime_s and its split are on the same clock
  std::uint64_t node_limit = 0;   // CT nodes expanded; 0 = unlimited
  std::uint64_t seed = 0;         // the only source of randomness (tie-breaking)
  // Typed, never null: by name with selector_type() and heuristic_type(), or set_named_options() (below).
  const SelectorType* selector = &default_selector();  // o0 | earliest | random | o1 | o2 | o1o2 | linear
  std::vector<double> linear_weights;  // the "linear" selector's weights, one per feature (features.hpp)
  bool o0_when_cardinals = false;      // "linear": choose by O0 at nodes with two or more cardinal conflicts
                                       // (what the authors' code did silently; off by default)
  std::size_t shortlist = 0;           // "linear": the first of the model's top `shortlist` conflicts (non-
                                       // cardinal ones skipped) whose children both raise g + h (O1's
                                       // lookahead), else its top pick; 0: the model's top pick decides, the
                                       // paper's selector
  const HeuristicType* heuristic = &default_heuristic();  // none | cg | dg | wdg
  bool bypass = true;
  // The reasoning modules' switches, each named by its registry entry (reasoning_types() in reasoning.hpp).
  bool target = false;            // target reasoning: Target conflicts split by length constraints
                                  // (target_reasoning.hpp); off: split by vertex constraints as in the paper
  bool corridor = false;          // corridor reasoning: vertex and edge conflicts of agents crossing a corridor in
                                  // opposite directions split by range constraints (corridor_reasoning.hpp)
  bool rectangle = false;         // rectangle reasoning: vertex conflicts of agents crossing a rectangle of equally
                                  // short paths split by barrier constraints (rectangle_reasoning.hpp)
  int pair_node_budget = 16;      // CT expansions of each 2-agent WDG sub-search before its bound is used
  int threads = 0;                // threads scoring a node's children when recording (0: all cores); the
                                  // recorded data are the same for every number
  bool reuse_lookahead = true;    // lookaheads reuse low-level searches across nodes (same results, faster);
                                  // off only to measure what it saves
  double memory_limit_mb = 0;     // resident memory at which the search stops; 0 = default_memory_limit_mb()
                                  // (80% of the smaller of physical memory and the cgroup limit)
};

// Throws InputError naming the first bad option: a time limit that is not a positive number, a negative or
// NaN memory limit, a pair budget below 1, linear weights of the wrong length or not finite. solve() calls it
// first; front ends call it before reading any input.
void validate_options(const SolverOptions& options);
// The front ends' way in: sets the heuristic and the selector from the names a user gives and validates the
// options, reporting the first problem in the order the names and the other options have always been checked
// (an unknown name lists the known ones).
void set_named_options(SolverOptions& options, const std::string& heuristic, const std::string& selector);

// A short name of the configuration: CBS, ICBS, CBSH-CG, CBSH-DG, CBSH2-WDG, then each reasoning module's suffix in
// the registry's order (reasoning.hpp: "+T" with target reasoning, "+C" with corridor, "+R" with rectangle),
// "+selector" when it is not the configuration's usual one and "-nobypass" / "+bypass" when that differs from
// its usual setting (CBSH2-WDG+T, CBSH2-WDG+C, CBSH2-WDG+T+C+o1, ...).
std::string solver_name(const SolverOptions& options);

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
  double heuristic_s = 0;     // CG/DG/WDG, including 2-agent sub-searches and the MDDs they need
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

// Solves optimally (sum of costs) within the limits. Deterministic for given inputs and options; the time
// limit alone can change where an unsolved run stops. Throws InputError for bad options.
// With an observer, every conflict selection is reported to it (node_observer.hpp); the extra lookahead this
// takes is oracle time, and the memoised pair weights it leaves may steer the search slightly differently.
class NodeObserver;
SolveResult solve(const Instance& instance, const SolverOptions& options, NodeObserver* observer = nullptr);
// What becomes of the search's memory (its CT) when it ends. Free: freed before solve returns. LeaveToExit: left
// allocated, for a caller that exits right after (the executable): freeing a CT of gigabytes takes seconds
// that the process's time limit would not cover.
enum class Teardown : unsigned char { Free, LeaveToExit };
// The same within a deadline that started earlier (the executable's also covers reading the input);
// options.time_limit_s is then ignored.
class Deadline;
SolveResult solve(const Instance& instance, const SolverOptions& options, NodeObserver* observer,
                  const Deadline& deadline, Teardown teardown = Teardown::Free);

}  // namespace mlcbs
