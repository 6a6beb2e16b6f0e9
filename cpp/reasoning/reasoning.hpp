#pragma once
// The symmetry-reasoning interface and the registry of modules. A module marks the conflicts it splits
// (Conflict::reasoning), classifies them, keeps what their split needs (Conflict::payload) and gives their
// children's constraints; its registry entry says its place in O0's order and its feature columns. The search runs
// the modules its options switch on, in the registry's order. Adding one: its own file pair (a class deriving from
// ReasoningModule), its Reasoning value (conflict.hpp) and one entry in reasoning_types() (reasoning.cpp), which
// makes its option too.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/conflict.hpp"
#include "core/ct_node.hpp"
#include "core/deadline.hpp"
#include "core/grid.hpp"
#include "core/profiler.hpp"
#include "low_level/mdd.hpp"

namespace mlcbs {

// One search's instance of a module (a 2-agent WDG sub-search has its own, from for_sub_search()). Its hooks may
// run on several lookahead threads at once: what it memoises must be thread-safe.
class ReasoningModule {
 public:
  using View = std::vector<const AgentState*>;  // every agent's state at the node
  using PathOf = std::function<const Path&(int agent)>;
  using MddOf = std::function<std::shared_ptr<const Mdd>(int agent)>;  // the agent's MDD at the node

  explicit ReasoningModule(Reasoning owns) : owns_(owns) {}
  virtual ~ReasoningModule() = default;
  // The mark of the conflicts it splits.
  Reasoning owns() const { return owns_; }

  // Marks those of conflicts[from..], just found between the node's paths (path_of), that it splits.
  virtual void mark(std::vector<Conflict>& conflicts, std::size_t from, const PathOf& path_of) const = 0;
  // A conflict copied to a node where its agents' constraints differ (same paths): whatever classification decided
  // at the other node no longer holds.
  virtual void reclassify(Conflict&, const Path& /*p1*/, const Path& /*p2*/) const {}
  // Classifies a conflict it marked. False: it gives the conflict up at this node (marks it None), and the search
  // classifies it as a plain one.
  virtual bool classify(Conflict& c, const View& view, const MddOf& mdd_of, const Deadline& deadline) = 0;
  // Whether it takes plain conflicts when they are classified (upgrade()): the search then classifies every node.
  virtual bool upgrades() const { return false; }
  // May take a plain conflict (None) just classified from its agents' MDDs at their paths.
  virtual void upgrade(Conflict&, const Path& /*p1*/, const Path& /*p2*/, const Mdd& /*mdd1*/,
                       const Mdd& /*mdd2*/) const {}
  // The constraints of child `side` of a conflict it marked; nullopt: it is split as a plain one. `profiler` is the
  // calling worker's.
  virtual std::optional<ConstraintList> split(const Conflict& c, int side, const View& view, const Deadline& deadline,
                                              Profiler& profiler) = 0;
  // A lower bound on how much child `side` of a conflict it marked raises the node's g, known before building it
  // (see plain_split_rise() in conflict.hpp, which the search uses for plain conflicts); none: built at once.
  virtual std::optional<int> split_rise(const Conflict&, int /*side*/, const View&) const { return std::nullopt; }
  // The module of a 2-agent sub-search of this one on the same grid: shares what depends on the grid alone. Null:
  // the sub-searches do without it.
  virtual std::unique_ptr<ReasoningModule> for_sub_search() const = 0;

 private:
  Reasoning owns_;
};

// Which modules are switched on, by their marks (SolverOptions::reasoning).
class ReasoningSet {
 public:
  bool has(Reasoning mark) const { return (bits_ >> static_cast<unsigned>(mark)) & 1u; }
  void set(Reasoning mark, bool on) {
    const std::uint32_t bit = 1u << static_cast<unsigned>(mark);
    bits_ = on ? bits_ | bit : bits_ & ~bit;
  }
  bool empty() const { return bits_ == 0; }
  bool operator==(const ReasoningSet& other) const { return bits_ == other.bits_; }

 private:
  std::uint32_t bits_ = 0;
};

// A module by name (its option's too), its part of the solver's name, its place among O0's ranks, its feature columns and
// what makes it for a search on a grid.
struct ReasoningType {
  const char* name;              // "target", "corridor", "pseudo_corridor", "rectangle", "area" (Python's keyword)
  const char* cli_name;          // the executable's option: "target", ..., "pseudoCorridor"
  const char* suffix;            // "+T", "+C", "+PC", "+R", "+A" (solver_name() in cbs.hpp)
  const char* help;              // one sentence for the option table (option_table.hpp)
  Reasoning mark;                // of the conflicts it splits
  // O0 orders conflicts by class, then by this rank (lower first; plain conflicts have kPlainRank), then by time.
  int o0_rank;
  // Its feature columns (features.hpp), each null when it has none: whether the conflict is its (`flag_feature`) and
  // the size of the symmetry it found (`size_feature`, Conflict::symmetry_size). A module with columns makes a new
  // feature schema (kNumFeatures, kFeatureSchemaVersion); one without leaves the models as they are.
  const char* flag_feature;
  const char* size_feature;
  std::unique_ptr<ReasoningModule> (*make)(const Grid& grid);
};
inline constexpr int kPlainRank = 2;
// Every module, in the order the search runs them and the solver's name lists them: target, corridor,
// pseudo-corridor, rectangle, area. The order is part of the outputs: target marks first (corridor, then
// pseudo-corridor, mark only unmarked conflicts), rectangle takes only the conflicts the others leave plain once
// classified, and area those rectangle leaves.
const std::vector<ReasoningType>& reasoning_types();
// The entry of the module that marks `mark`'s conflicts; null for None.
const ReasoningType* reasoning_type(Reasoning mark);
// O0's rank of a conflict marked `mark` (the entry's, kPlainRank for None).
int o0_rank(Reasoning mark);

using ReasoningModules = std::vector<std::unique_ptr<ReasoningModule>>;

}  // namespace mlcbs
