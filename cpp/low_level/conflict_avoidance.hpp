#pragma once
// Conflict-avoidance table: how many conflicts a step would have with the other agents' current paths.
// Kept up to date incrementally: the search hands it each CT node's paths, and only agents whose path
// changed since the last node are removed and re-added. Queries exclude the planning agent's own old path.
#include <cstdint>
#include <vector>

#include "core/flat_map.hpp"
#include "core/grid.hpp"
#include "core/solution.hpp"

namespace mlcbs {

class ConflictAvoidanceTable {
 public:
  ConflictAvoidanceTable(const Grid& grid, int num_agents)
      : width_(grid.width()), paths_(num_agents, nullptr), costs_(num_agents, 0), cells_(grid.num_cells()),
        used_((static_cast<std::size_t>(grid.num_cells()) + 63) / 64, 0), visits_(grid.num_cells()) {}

  // Makes `path` (which must outlive its use here) the current path of `agent`.
  void set_path(int agent, const Path* path);
  // Forgets `agent`'s path (before the memory holding it changes).
  void clear_path(int agent);

  // Conflicts of being at `to` at time t after moving from `from` (from == to: waiting): vertex conflicts,
  // including with agents resting at their goals, plus swaps. `own` is the planning agent's old path, or null.
  int step_conflicts(int from, int to, int t, const Path* own) const {
    // Every conflict term needs some path at `to` (a move to -> from included), the own old path too; most steps
    // of a search go where no path is, so that case is answered here, inline.
    return used(to) ? used_step_conflicts(from, to, t, own) : 0;
  }
  // Conflicts of resting at `goal` from time t on: later visits of other agents to that cell.
  int resting_conflicts(int goal, int t, const Path* own) const;
  // After this time step no other agent moves.
  int horizon() const { return horizon_; }
  // The times some path is at `cell` while travelling (the planning agent's old path included), and the time an
  // agent starts resting there (kNever: none): where step_conflicts() at the cell can change.
  const std::vector<int>& visit_times(int cell) const { return visits_[cell]; }
  int rest_from(int cell) const { return cells_[cell].rest_from; }
  static constexpr int kNever = 1 << 30;

 private:
  void apply(const Path& path, int delta);

  int width_;
  int horizon_ = 0;
  std::vector<const Path*> paths_;
  std::vector<int> costs_;
  FlatMap at_;                             // vertex_key(cell, t) -> agents there while travelling
  FlatMap moves_;                          // move_key(from, to, t) -> agents making that move
  // What step_conflicts asks of a cell first, in one place (one cache miss on a large map).
  struct CellUse {
    int visits = 0;          // how many (agent, time) visits while travelling: visits_[cell].size()
    int rest_from = kNever;  // the time an agent starts resting there (kNever: none)
  };
  std::vector<CellUse> cells_;
  // One bit per cell: whether any path uses it (visits or rests). Small enough to stay in cache, and a step
  // onto an unused cell has no conflict at all (step_conflicts), which is most steps.
  std::vector<std::uint64_t> used_;
  bool used(int cell) const { return used_[static_cast<std::size_t>(cell) >> 6] >> (cell & 63) & 1; }
  void refresh_used(int cell);
  int used_step_conflicts(int from, int to, int t, const Path* own) const;
  std::vector<std::vector<int>> visits_;   // cell -> times some agent is there while travelling
};

}  // namespace mlcbs
