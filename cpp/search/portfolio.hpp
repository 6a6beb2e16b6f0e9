#pragma once
// A portfolio of two CT searches of one problem on one thread, in turns: O0, and O0 with its ties (conflicts of one
// class and kind) to the latest conflict instead of the earliest. Both are optimal; the first to finish answers.
// Searches that differ only in the order of equally ranked conflicts can differ by orders of magnitude in CT nodes,
// either way round, from instance to instance: in turns, the pair takes about twice the faster one's time.
#include "search/search.hpp"

namespace mlcbs {

// `options.selector` is o0; its node limit counts both searches' expansions. The counters are the two searches'
// sums (the MDD cache and the heuristic, which they share, counted once), the bound the larger of theirs.
SolveResult run_portfolio(const SearchProblem& problem, const SolverOptions& options, const Deadline& deadline);

}  // namespace mlcbs
