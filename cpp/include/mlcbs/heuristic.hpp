#pragma once
// Admissible CT-node heuristics from pairwise agent dependencies (Felner et al. 2018; Li et al. 2019):
// CG (cardinal conflict graph), DG (dependency by MDD merge), WDG (edge weight = extra cost of the pair,
// from a small 2-agent search); h = minimum (weighted) vertex cover of the graph.
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "mlcbs/ct_node.hpp"
#include "mlcbs/deadline.hpp"
#include "mlcbs/mdd.hpp"

namespace mlcbs {

enum class HeuristicKind { None, CG, DG, WDG };

// A heuristic by name: the option's value, the name of the configuration it makes (solver_name() in cbs.hpp) and
// what computes it. Options hold a pointer to its registry entry, so that the engine compares no names.
struct HeuristicType {
  const char* name;         // "none", "cg", "dg", "wdg"
  const char* solver_name;  // "ICBS", "CBSH-CG", "CBSH-DG", "CBSH2-WDG"
  HeuristicKind kind;
  bool bounds() const { return kind != HeuristicKind::None; }  // false: h is the pathmax bound alone
};
// Every heuristic, in the order an unknown name's error lists them.
const std::vector<HeuristicType>& heuristic_types();
// Throws InputError for an unknown name, listing the known ones.
const HeuristicType& heuristic_type(const std::string& name);
const HeuristicType& default_heuristic();  // "wdg"

struct HeuristicStats {
  std::uint64_t pair_searches = 0;  // 2-agent sub-searches run (WDG)
  std::uint64_t memo_hits = 0;      // pair weights found in the memo (equal constraint sets)
  std::uint64_t parent_reuses = 0;  // pair weights copied from the parent (neither agent replanned)
  std::uint64_t merges = 0;         // MDD merges run to test dependency
};

class PairwiseHeuristic {
 public:
  // The MDD of an agent at the node being evaluated, at its current cost.
  using MddOf = std::function<std::shared_ptr<const Mdd>(int agent)>;
  // A lower bound on (ideally, the optimum of) the two agents' joint sum of costs under their constraints.
  using SolvePair = std::function<int(int a, int b)>;

  explicit PairwiseHeuristic(HeuristicKind kind) : kind_(kind) {}

  // Thread-safe: lookahead children are evaluated on several threads, sharing the memo (its weights are
  // the same whichever thread computes them first).

  // h of `node`, whose conflicts are all classified; stores the pair weights in node.pair_weights.
  // Throws TimeLimitReached once the deadline has passed.
  int evaluate(CTNode& node, const std::vector<const AgentState*>& view, const MddOf& mdd_of,
               const SolvePair& solve_pair, const Deadline& deadline);
  HeuristicStats stats() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return stats_;
  }

 private:
  struct MemoEntry {
    int a, b;
    ConstraintSetPtr ca, cb;
    int weight;
  };
  int pair_weight(int a, int b, bool cardinal, const CTNode& node, const std::vector<const AgentState*>& view,
                  const MddOf& mdd_of, const SolvePair& solve_pair);

  HeuristicKind kind_;
  mutable std::mutex mutex_;  // guards memo_ and stats_
  HeuristicStats stats_;
  std::unordered_map<std::uint64_t, std::vector<MemoEntry>> memo_;
};

}  // namespace mlcbs
