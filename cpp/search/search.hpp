#pragma once
// The CT search engine behind solve(); also runs the sub-problems of agent groups (WDG's pairs, the cluster
// bound's clusters).
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <queue>
#include <vector>

#include "core/ct_node.hpp"
#include "core/deadline.hpp"
#include "core/profiler.hpp"
#include "core/rng.hpp"
#include "heuristics/heuristic.hpp"
#include "low_level/conflict_avoidance.hpp"
#include "low_level/low_level.hpp"
#include "low_level/low_level_memo.hpp"
#include "low_level/mdd.hpp"
#include "options/solver_options.hpp"
#include "reasoning/reasoning.hpp"
#include "search/node_observer.hpp"
#include "search/solve_result.hpp"
#include "selection/conflict_selector.hpp"
#include "selection/node_view.hpp"

namespace mlcbs {

// What a search solves: agents (their global ids key the shared MDD cache), optional initial constraints
// and initial paths (which must be cost-minimal under those constraints).
struct SearchProblem {
  const Grid* grid;
  std::vector<int> agent_ids, starts, goals;
  std::vector<const std::vector<int>*> distance_to_goal;
  std::vector<ConstraintSetPtr> constraints;  // empty: none
  std::vector<const Path*> paths;             // empty: plan at the root
  // Distances from every agent's start: with them, a lookahead reuses low-level searches across nodes
  // (low_level_memo.hpp). Empty: no reuse.
  std::vector<const std::vector<int>*> distance_from_start;
};

// Thrown when resident memory passes the limit inside a node's expansion (a lookahead can build hundreds
// of children); caught by the top-level run() as status memory_limit.
struct MemoryLimitReached {};

// The low level's buffers and a conflict-avoidance table, sized for the grid: a search owns one, and lends
// another to its 2-agent WDG sub-searches, which are many and short (building these for each costs more than
// the sub-search on a large map).
struct SearchScratch {
  SearchScratch(const Grid& grid, int num_agents) : astar(grid), avoid(grid, num_agents) {}
  SpaceTimeAStar astar;
  ConflictAvoidanceTable avoid;  // empty between uses by sub-searches
};

// What a thread needs of its own to build lookahead children: low-level buffers, a scratch for the WDG
// sub-searches, counters and a profiler. The search's own is its worker 0; build_all's threads use the others,
// whose time is inside the oracle's on the search's thread.
// (The MDD cache, the pair-weight memo and the low-level memo are shared and thread-safe.)
struct Worker {
  SpaceTimeAStar& astar;
  SolverStats& stats;
  Profiler& profiler;
  std::unique_ptr<SearchScratch> pair_scratch;  // made on first use
};

class Search {
 public:
  static constexpr std::size_t kMddCacheNodes = std::size_t(1) << 24;  // a private MDD cache: about 200 MB at most
  // `mdds` may be shared with an enclosing search (same grid and agent ids); null: a private cache.
  // `observer` (optional) is told of every conflict selection.
  // `features` gives the nodes' features when the selector or the observer reads them (then it must be given).
  // `scratch` (optional) is borrowed instead of made, and handed back empty.
  // `enclosing` (optional) are the reasoning modules of an enclosing search on the same grid with the same options,
  // whose grid-wide state this one shares (ReasoningModule::for_sub_search()); null: made from the options.
  // `heuristic` (optional) is shared with another search of the same problem and options' heuristic (its memos
  // key on constraint sets and on the shared MDD cache's MDDs); null: made from the options.
  Search(const SearchProblem& problem, const SolverOptions& options, const Deadline& deadline, MddCache* mdds,
         NodeObserver* observer = nullptr, FeatureProvider* features = nullptr, SearchScratch* scratch = nullptr,
         const ReasoningModules* enclosing = nullptr, Heuristic* heuristic = nullptr);
  ~Search();
  Search(const Search&) = delete;
  Search& operator=(const Search&) = delete;
  // Runs to a status. With propagate_timeout, TimeLimitReached and MemoryLimitReached escape (sub-searches),
  // else they are a status.
  SolveResult run(bool propagate_timeout = false);
  // The same in turns with other work: runs until a status (returned), or until `pause()` holds between two
  // expansions (nullopt: call again to go on from there). Null `pause`: never.
  std::optional<SolveResult> run_until(const std::function<bool()>& pause, bool propagate_timeout = false);
  // Ends a paused search with `status` (its bound and counters so far).
  SolveResult stop(Status status);
  std::uint64_t expanded() const { return stats_.hl_expanded; }
  // The process exits after this search: what a timeout interrupts (a lookahead's children) is not freed either.
  void leave_memory_to_exit() { leave_to_exit_ = true; }

 private:
  std::optional<Status> search(const std::function<bool()>& pause);  // nullopt: paused
  CTNode* make_root();
  friend class NodeLookahead;  // builds children as the search does (node_lookahead.hpp)
  void expand(CTNode& node, std::vector<const AgentState*>& view);
  std::size_t choose_conflict(const NodeView& node, Lookahead* lookahead, FeatureSource* features);
  // Gives every conflicting pair of the node a weight (the features read them), when the heuristic has one to give.
  void complete_pair_weights(CTNode& node, const std::vector<const AgentState*>& view);
  // The functions below may run on any worker's thread during a lookahead: they touch only `w`, the node
  // they build, and the shared thread-safe caches.
  void evaluate_child(Worker& w, CTNode& child);
  // With `versions` (of the view), the low-level search may be reused from an earlier node (memo_).
  std::unique_ptr<CTNode> make_child(Worker& w, const CTNode& parent, const std::vector<const AgentState*>& view,
                                     const Conflict& conflict, int side,
                                     const LowLevelMemo::Versions* versions = nullptr);
  // A lower bound on the g of child `side` of `conflict` known before its low-level search, when the child may be
  // deferred (the conflict's module's split_rise(), or plain_split_rise() for a plain conflict). Else none.
  std::optional<int> deferred_g(const CTNode& parent, const std::vector<const AgentState*>& view,
                                const Conflict& conflict, int side) const;
  // That child, unbuilt: its g the bound `g`, its h the pathmax bound, its paths planned when first popped.
  std::unique_ptr<CTNode> make_deferred(const CTNode& parent, int g, const Conflict& conflict, int side) const;
  // Builds a deferred node in place from its parent (false: infeasible).
  bool build_deferred(CTNode& node);
  // The module that splits conflicts marked `reasoning`; null for None.
  ReasoningModule* owner(Reasoning reasoning) const;
  // The constraints child `side` of `conflict` adds, by the conflict's reasoning.
  ConstraintList split(Worker& w, const Conflict& conflict, int side, const std::vector<const AgentState*>& view);
  // A conflict copied to a node where its agents' constraints differ from where it was classified: its class is
  // unknown again, and the reasoning modules may mark it again (reclassify()).
  void reclassify(Conflict& c, const std::vector<const AgentState*>& view) const;
  // What make_child did to an agent: gave it a new constraint, and replanned it (its path changed).
  static constexpr char kConstrained = 1, kReplanned = 2;
  // Appends the conflicts of every replanned agent (changed[agent] & kReplanned; its new path in `states`, the
  // child's) against all others (a pair of two replanned agents once); the reasoning modules mark them.
  void find_replanned_conflicts(const std::vector<char>& changed, const std::vector<const AgentState*>& view,
                                const std::vector<AgentState>& states, std::vector<Conflict>& out) const;
  void classify(Worker& w, CTNode& node, const std::vector<const AgentState*>& view);
  int evaluate_heuristic(Worker& w, CTNode& node, const std::vector<const AgentState*>& view);
  int solve_group(Worker& w, const std::vector<const AgentState*>& view, const std::vector<int>& agents);
  std::shared_ptr<const Mdd> mdd_of(const AgentState& state);
  Path plan(Worker& w, int agent, const ConstraintSet& constraints, const ConflictAvoidanceTable* avoid,
            const Path* old_path);
  // Worker i (0: the search's own); the others are made on first use.
  Worker& worker(int i);
  void finish(SolveResult& result);

  struct WorseNode {
    bool operator()(const CTNode* a, const CTNode* b) const;
  };

  const SearchProblem& problem_;
  SolverOptions options_;
  const Deadline& deadline_;
  Rng rng_;
  std::unique_ptr<ConflictSelector> selector_;
  std::unique_ptr<SearchScratch> own_scratch_;
  SearchScratch& scratch_;
  SpaceTimeAStar& astar_;
  std::unique_ptr<MddCache> own_mdds_;
  MddCache* mdds_;
  std::unique_ptr<Heuristic> own_heuristic_;
  Heuristic* heuristic_;  // null: none (h is the pathmax bound)
  ConflictAvoidanceTable& avoid_;  // follows the paths of the node being expanded
  NodeObserver* observer_;
  ObserverNeeds observer_needs_;  // what it asks computed at every selection
  ReasoningModules reasoning_;    // those switched on, in the registry's order (reasoning.hpp)
  bool classify_all_;             // every conflict needs its cardinality (heuristic, selector, recorder or reasoning)
  FeatureProvider* features_;     // null when nothing reads features
  std::vector<int> individual_costs_;
  std::vector<std::unique_ptr<CTNode>> nodes_;
  std::priority_queue<CTNode*, std::vector<CTNode*>, WorseNode> open_;
  SolverStats stats_;
  // The runtime split of stats_, filled in by finish(), on the budget's clock (the process's CPU time with clock =
  // cpu, which then includes the lookahead threads' time inside the oracle section, as runtime_s does).
  Profiler profiler_;  // on the steady clock; under a CPU budget its split is scaled to the CPU runtime
  Worker main_worker_{astar_, stats_, profiler_, nullptr};
  struct ExtraWorker {  // a worker that owns what it refers to
    explicit ExtraWorker(const Grid& grid) : astar(grid) {}
    SpaceTimeAStar astar;
    SolverStats stats;
    Profiler profiler;
    Worker worker{astar, stats, profiler, nullptr};
  };
  std::vector<std::unique_ptr<ExtraWorker>> extra_workers_;
  int threads_;                        // for lookaheads that build every child (recording)
  double memory_limit_mb_;
  bool leave_to_exit_ = false;
  CTNode* root_ = nullptr;  // made by the first run
  SolveResult result_;      // its bound so far, and the solution once found
  bool observer_stopped_ = false;  // the observer answered Stop (a full recorder)
  std::atomic<std::uint64_t> children_built_{0};  // the memory limit is checked every few children
  std::atomic<std::uint64_t> next_version_{1};    // AgentState::version of the next state created or changed
  std::unique_ptr<LowLevelMemo> memo_;
};

}  // namespace mlcbs
