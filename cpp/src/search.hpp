#pragma once
// The CT search engine behind solve(); also runs the 2-agent sub-problems of the WDG heuristic.
#include <memory>
#include <queue>
#include <vector>

#include "mlcbs/cbs.hpp"
#include "mlcbs/conflict_avoidance.hpp"
#include "mlcbs/conflict_selector.hpp"
#include "mlcbs/ct_node.hpp"
#include "mlcbs/deadline.hpp"
#include "mlcbs/features.hpp"
#include "mlcbs/heuristic.hpp"
#include "mlcbs/low_level.hpp"
#include "mlcbs/mdd.hpp"
#include "mlcbs/node_observer.hpp"
#include "mlcbs/rng.hpp"

namespace mlcbs {

// What a search solves: agents (their global ids key the shared MDD cache), optional initial constraints
// and initial paths (which must be cost-minimal under those constraints).
struct SearchProblem {
  const Grid* grid;
  std::vector<int> agent_ids, starts, goals;
  std::vector<const std::vector<int>*> distance_to_goal;
  std::vector<ConstraintSetPtr> constraints;  // empty: none
  std::vector<const Path*> paths;             // empty: plan at the root
};

// Thrown when resident memory passes the limit inside a node's expansion (a lookahead can build hundreds
// of children); caught by the top-level run() as status memory_limit.
struct MemoryLimitReached {};

class Search {
 public:
  // `mdds` may be shared with an enclosing search (same grid and agent ids); null: a private cache.
  // `observer` (optional) is told of every conflict selection.
  Search(const SearchProblem& problem, const SolverOptions& options, const Deadline& deadline, MddCache* mdds,
         NodeObserver* observer = nullptr);
  // Runs to a status. With propagate_timeout, TimeLimitReached and MemoryLimitReached escape (sub-searches),
  // else they are a status.
  SolveResult run(bool propagate_timeout = false);

 private:
  Status search(SolveResult& result);
  CTNode* make_root();
  class NodeLookahead;
  class NodeFeatures;
  Eigen::MatrixXd node_features(CTNode& node, const std::vector<const AgentState*>& view);
  void expand(CTNode& node, std::vector<const AgentState*>& view);
  std::size_t choose_conflict(const CTNode& node, NodeLookahead* lookahead, NodeFeatures* features);
  void report_selection(const CTNode& node, NodeLookahead& lookahead, NodeFeatures& features, std::size_t chosen);
  void evaluate_child(CTNode& child);
  std::unique_ptr<CTNode> make_child(const CTNode& parent, const std::vector<const AgentState*>& view,
                                     const Conflict& conflict, int side);
  void find_agent_conflicts(int agent, const Path& path, const std::vector<const AgentState*>& view,
                            std::vector<Conflict>& out) const;
  void classify(CTNode& node, const std::vector<const AgentState*>& view);
  int evaluate_heuristic(CTNode& node, const std::vector<const AgentState*>& view);
  int solve_pair(const std::vector<const AgentState*>& view, int a, int b);
  std::shared_ptr<const Mdd> mdd_of(const AgentState& state);
  Path plan(int agent, const ConstraintSet& constraints, const ConflictAvoidanceTable* avoid, const Path* old_path);
  void finish(SolveResult& result);

  struct WorseNode {
    bool operator()(const CTNode* a, const CTNode* b) const;
  };

  const SearchProblem& problem_;
  SolverOptions options_;
  HeuristicKind heuristic_kind_;
  const Deadline& deadline_;
  Rng rng_;
  std::unique_ptr<ConflictSelector> selector_;
  SpaceTimeAStar astar_;
  std::unique_ptr<MddCache> own_mdds_;
  MddCache* mdds_;
  PairwiseHeuristic heuristic_;
  ConflictAvoidanceTable avoid_;  // follows the paths of the node being expanded
  NodeObserver* observer_;
  bool classify_all_;             // every conflict needs its cardinality (heuristic, selector or recorder)
  ResolutionCounts resolved_;     // conflicts split on so far (features 6-11)
  std::vector<int> individual_costs_;
  std::vector<std::unique_ptr<CTNode>> nodes_;
  std::priority_queue<CTNode*, std::vector<CTNode*>, WorseNode> open_;
  SolverStats stats_;
  double memory_limit_mb_;
  std::uint64_t children_built_ = 0;  // the memory limit is checked every few children
};

}  // namespace mlcbs
