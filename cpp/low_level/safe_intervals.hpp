#pragma once
// Safe-interval path planning (Phillips and Likhachev, ICRA 2011) for one agent, under every constraint kind the
// space-time A* honours and with its ties toward fewer conflicts. A state is a cell and one of its intervals: a
// maximal run of time steps without a vertex constraint at the cell and with the same other agents there. Waiting
// inside an interval changes nothing but the time and the conflicts counted, so the earliest arrival with the
// fewest conflicts stands for every later one: an agent that must wait hundreds of steps (its goal held by a
// length constraint) costs a few states per cell instead of one per cell and time step. Its paths cost what the
// space-time A*'s cost (tests compare them on random constraint sets). The conflicts are counted per time step as
// the A* counts them; where waiting before a move costs fewer conflicts than waiting after it, the move is tried
// at the earliest and at the latest time only, so the fewest-conflicts tie-break is then not exhaustive.
#include <cstdint>
#include <utility>
#include <vector>

#include "core/deadline.hpp"
#include "core/flat_map.hpp"
#include "core/grid.hpp"
#include "core/solution.hpp"
#include "low_level/closing_cells.hpp"
#include "low_level/path_request.hpp"

namespace mlcbs {

class SafeIntervalSearch {
 public:
  explicit SafeIntervalSearch(const Grid& grid);

  // A shortest path that respects the constraints, with few conflicts in `avoid`; empty when the agent cannot
  // reach its goal. Polls the deadline (throws TimeLimitReached).
  Path find_path(const PathRequest& request, const Deadline& deadline);

  std::uint64_t expanded() const { return expanded_; }
  std::uint64_t generated() const { return generated_; }

 private:
  static constexpr int kForever = 1 << 30;  // the end of a cell's last interval
  struct Interval {
    int lo, hi;  // time steps, hi = kForever for the last
    int wait;    // conflicts per time step spent there
    bool waited_into;  // reachable by waiting from the cell's previous interval (which ends at lo - 1)
  };
  struct Node {
    int loc, interval, t, conflicts, parent;
    bool moved;     // arrived by a move (or is the start), not by waiting into the interval
    bool terminal;  // the path ends here and the agent rests at the goal
  };
  struct Entry {
    int f, conflicts, left, t, node;  // left: the distance bound to the goal
  };
  // Heap order: smallest f, then fewest conflicts, then closest to the goal, then earliest. Where f is equal
  // because the agent must wait anyway, the earliest arrival at a cell is expanded first and the later ones it
  // dominates are not; elsewhere closest to the goal is deepest, as in the space-time A*.
  struct Worse {
    bool operator()(const Entry& a, const Entry& b) const {
      if (a.f != b.f) return a.f > b.f;
      if (a.conflicts != b.conflicts) return a.conflicts > b.conflicts;
      if (a.left != b.left) return a.left > b.left;
      if (a.t != b.t) return a.t > b.t;
      return a.node > b.node;
    }
  };
  struct Label {  // an expanded arrival, for the dominance test
    int t, conflicts;
    bool moved;
    int next;  // the interval's previous label, -1 at the end
  };

  void start_call(const PathRequest& request);
  // The cell's intervals, in time order, built on the first request of a call: [begin, end) of intervals_.
  std::pair<int, int> intervals_of(int loc);
  // Whether an expanded arrival in the same interval makes `n` redundant; records `n` when not.
  bool dominated(const Node& n, int wait, bool goal_by_move);

  const Grid& grid_;
  ClosingCells closing_;
  std::uint64_t expanded_ = 0, generated_ = 0;
  const PathRequest* request_ = nullptr;
  // This call's views, reset by start_call.
  std::vector<std::pair<int, int>> hard_;   // vertex-constrained (cell, time), sorted
  std::vector<int> edge_times_;             // sorted, unique
  FlatMap hard_first_;                      // cell -> its first index in hard_
  std::vector<int> first_interval_, interval_count_;  // per cell; -1: not built this call
  std::vector<int> built_cells_;
  std::vector<Interval> intervals_;
  std::vector<int> events_;
  std::vector<Node> nodes_;
  std::vector<Entry> open_;
  std::vector<Label> labels_;
  FlatMap last_label_;  // (cell, interval) -> index of its newest label
};

}  // namespace mlcbs
