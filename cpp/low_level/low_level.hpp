#pragma once
// Space-time A* for one agent: 4-neighbour moves and waits, exact BFS distances as heuristic, every constraint
// kind of constraints.hpp (vertex, edge, length, vertex-from), goal holding, ties toward fewer conflicts with the
// other agents' paths (FOCAL, w = 1).
#include <cstdint>
#include <vector>

#include "core/constraints.hpp"
#include "core/deadline.hpp"
#include "core/grid.hpp"
#include "core/solution.hpp"
#include "low_level/closing_cells.hpp"
#include "low_level/conflict_avoidance.hpp"
#include "low_level/path_request.hpp"
#include "low_level/safe_intervals.hpp"

namespace mlcbs {

class SpaceTimeAStar {
 public:
  explicit SpaceTimeAStar(const Grid& grid) : grid_(grid), closing_(grid), safe_intervals_(grid) {}

  // A shortest path that respects the constraints and, among those, has the fewest conflicts in `avoid` (unless
  // the tie-break budget runs out, see find_path). Empty when the agent cannot reach its goal. Polls the deadline
  // (throws TimeLimitReached).
  Path find_path(const PathRequest& request, const Deadline& deadline);

  std::uint64_t expanded() const { return expanded_ + safe_intervals_.expanded(); }
  std::uint64_t generated() const { return generated_ + safe_intervals_.generated(); }
  // Whether find_path plans by safe intervals (safe_intervals.hpp) the agents that must wait more than kLongWait
  // steps for their goal (a length or vertex constraint there), instead of time step by time step.
  void set_safe_intervals(bool on) { use_safe_intervals_ = on; }
  static constexpr int kLongWait = 20;
  // Expansions a search spends with fewest conflicts first before it starts again depth first (at least 1;
  // ~0 never gives up).
  void set_tie_break_budget(std::uint64_t expansions) { tie_break_budget_ = expansions > 0 ? expansions : 1; }

 private:
  struct Node {
    int loc, t, conflicts, parent;
    bool terminal;  // the path ends here and the agent rests at the goal
  };
  struct Entry {
    int f, conflicts, t, node;
  };
  static constexpr std::uint64_t kTieBreakBudget = 250000, kNoBudget = ~std::uint64_t(0);
  // `budget`: expansions left, counted down (kNoBudget: unlimited); at 0 the search gives up and returns no path.
  template <bool kExtended>
  Path search(const PathRequest& request, const Deadline& deadline, bool depth_first, std::uint64_t& budget);

  const Grid& grid_;
  std::uint64_t expanded_ = 0, generated_ = 0;
  std::uint64_t tie_break_budget_ = kTieBreakBudget;
  // Reused between calls to avoid reallocation.
  std::vector<Node> nodes_;
  std::vector<Entry> open_;
  FlatMap closed_;
  ClosingCells closing_;  // extended searches: the bound under VertexFrom constraints, its distance maps cached
  SafeIntervalSearch safe_intervals_;
  bool use_safe_intervals_ = false;
};

}  // namespace mlcbs
