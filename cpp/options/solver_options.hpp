#pragma once
// The solver's options: what a search is asked to do, set by every front door from one table (option_table.hpp).
#include <cstdint>
#include <string>
#include <vector>

#include "core/deadline.hpp"
#include "heuristics/heuristic.hpp"
#include "reasoning/reasoning.hpp"
#include "selection/conflict_selector.hpp"

namespace mlcbs {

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
  bool clusters = false;          // the cluster bound on top of the heuristic (cluster_bound.hpp)
  bool bypass = true;
  bool safe_intervals = false;    // the low level plans by safe intervals (safe_intervals.hpp), not step by step
  bool portfolio = false;         // O0 and O0 with ties to the latest conflict, searching in turns (portfolio.hpp)
  // The reasoning modules switched on (each an option of its registry entry's name, reasoning_types()); none: plain
  // splits as in the paper.
  ReasoningSet reasoning;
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
// its usual setting, then "+SIPP" with safe intervals and "+PF" with the portfolio (CBSH2-WDG+T, CBSH2-WDG+C,
// CBSH2-WDG+T+C+o1, ...).
std::string solver_name(const SolverOptions& options);

// The modules the options switch on, in the registry's order, for a search on `grid`.
ReasoningModules make_reasoning(const SolverOptions& options, const Grid& grid);

}  // namespace mlcbs
