#pragma once
// Multi-valued decision diagrams: all cost-minimal paths of one agent at a given cost under its constraints
// (every kind of constraints.hpp), by level (time step). Built on demand and cached by (agent, cost, constraint set).
#include <cstdint>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "core/constraint_set.hpp"
#include "core/deadline.hpp"
#include "core/grid.hpp"

namespace mlcbs {

class Mdd {
 public:
  int cost() const { return static_cast<int>(level_offset_.size()) - 2; }
  // Number of cells at level t; after the cost the agent rests at its goal (width 1). Levels before 0: 1.
  int width(int t) const;
  // Node indices of level t are [level_begin(t), level_end(t)); t must be in 0..cost.
  int level_begin(int t) const { return level_offset_[t]; }
  int level_end(int t) const { return level_offset_[t + 1]; }
  int loc(int node) const { return loc_[node]; }
  const int* children_begin(int node) const { return &child_[child_offset_[node]]; }
  const int* children_end(int node) const { return &child_[0] + child_offset_[node + 1]; }
  std::size_t num_nodes() const { return loc_.size(); }
  // The node of level t at `cell` (a binary search: levels are sorted by cell); -1 when absent or t is not in
  // 0..cost.
  int node_at(int t, int cell) const;
  bool empty() const { return loc_.empty(); }

 private:
  friend class MddBuilder;
  std::vector<int> level_offset_;  // cost + 2 entries
  std::vector<int> loc_;
  std::vector<int> child_offset_;  // num_nodes + 1 entries
  std::vector<int> child_;
};

// True when the two agents cannot both follow cost-minimal paths (at these MDDs' costs) without a conflict:
// the product of the two MDDs, with vertex and swap conflicts removed, never reaches the last level.
// With a deadline, polls it (TimeLimitReached): the product of two long MDDs can have millions of states.
bool mdds_dependent(const Mdd& a, const Mdd& b, const Deadline* deadline = nullptr);
// The same, with the search's visited set turning dense after `dense_after` states (tests set it low).
bool mdds_dependent(const Mdd& a, const Mdd& b, std::size_t dense_after, const Deadline* deadline = nullptr);

// Prunes `a` to its paths that some path of `b` can follow without a vertex or swap conflict: of the nodes of `a`
// marked in `alive` (one flag per node, a path's nodes all marked), keeps marked those on such a path through marked
// nodes. True when it unmarked some; with every node unmarked no path of `a` is compatible with `b`. Gives up, with
// `alive` unchanged and false, when the product of the two MDDs passes `max_states` states.
bool mdd_keep_compatible(const Mdd& a, std::vector<char>& alive, const Mdd& b, std::size_t max_states,
                         const Deadline* deadline = nullptr);

// Whether every path of the MDD passes a node marked in `forbidden` (one flag per node): keeping the agent off
// them raises its cost.
bool mdd_cut_by_nodes(const Mdd& mdd, const std::vector<char>& forbidden);
// Whether every path of the MDD is at cell v at some time >= t, counting the rest at the goal after its cost
// (false for an empty MDD): then a VertexFrom(v, t) constraint raises the agent's cost.
bool mdd_visits_from(const Mdd& mdd, int v, int t);
// Whether every path of the MDD is at cell v at some time in [from, to], counting the rest at the goal after its
// cost (false for an empty MDD): then a Range(v, from, to) constraint raises the agent's cost. mdd_visits_from is
// the case to = infinity.
bool mdd_visits_during(const Mdd& mdd, int v, int from, int to);

// Builds MDDs; owns scratch arrays sized to the grid.
class MddBuilder {
 public:
  explicit MddBuilder(const Grid& grid) : grid_(grid), index_(grid.num_cells(), -1) {}
  // The paths of exactly `cost` steps that end at the goal and satisfy the constraints (the agent rests at its
  // goal after them). Empty when there are none.
  Mdd build(int start, int goal, int cost, const std::vector<int>& distance_to_goal, const ConstraintTable& constraints,
            const Deadline& deadline);

 private:
  template <bool kExtended>
  Mdd build(int start, int goal, int cost, const std::vector<int>& distance_to_goal, const ConstraintTable& constraints,
            const Deadline& deadline);

  const Grid& grid_;
  std::vector<int> index_;  // cell -> node index in the level being built, -1 when absent
  // Scratch of build(), kept to avoid reallocation (see there).
  std::vector<int> cells_, level_start_, new_index_, order_;
  std::vector<std::pair<int, int>> edges_;
  std::vector<char> alive_;
};

// MDDs keyed by (agent, cost, constraint set). Equal constraint sets reached on different branches hit.
// Thread-safe: lookahead children are evaluated on several threads; an MDD is built outside the lock, with a
// builder of its own, and the first one stored wins (they are equal).
class MddCache {
 public:
  MddCache(const Grid& grid, std::size_t max_nodes) : grid_(grid), max_nodes_(max_nodes) {}
  std::shared_ptr<const Mdd> get(int agent, int start, int goal, int cost, const std::vector<int>& distance_to_goal,
                                 const ConstraintSetPtr& constraints, const Deadline& deadline);
  std::uint64_t hits() const;
  std::uint64_t builds() const;

 private:
  struct Entry {
    int agent, cost;
    ConstraintSetPtr constraints;
    std::shared_ptr<const Mdd> mdd;
  };
  std::shared_ptr<const Mdd> find(std::uint64_t key, int agent, int cost, const ConstraintSet& constraints) const;

  const Grid& grid_;
  mutable std::mutex mutex_;
  std::vector<std::unique_ptr<MddBuilder>> idle_builders_;  // one per thread building at once
  std::size_t max_nodes_, stored_nodes_ = 0;  // the cache is emptied when it would exceed max_nodes_
  std::unordered_map<std::uint64_t, std::vector<Entry>> entries_;
  std::uint64_t hits_ = 0, builds_ = 0;
};

}  // namespace mlcbs
