#pragma once
// Corridor reasoning (Li, Harabor, Stuckey, Ma, Gange and Koenig, "New Techniques for Pairwise Symmetry Breaking in
// Multi-Agent Path Finding", ICAPS 2020; Li, Harabor, Stuckey and Koenig, "Pairwise Symmetry Reasoning for
// Multi-Agent Path Finding Search", AIJ 2021). Two agents that cross a corridor (a chain of cells of degree 2, in
// which no agent can pass another) in opposite directions collide there at every pair of their shortest paths, and
// vertex constraints push one of them back one time step per split. Corridor reasoning splits once on who goes
// first, with range constraints.
//
// The segment. A corridor conflict lies on a segment e1 = c_0, c_1, ..., c_k = e2 (k >= 2) of a chain: c_1 .. c_{k-1}
// (its interior) have degree 2, so the interior is entered and left only through e1 and e2. a1 crosses it towards
// e2, a2 towards e1. Corridors::find() picks the segment from the paths: e2 is where a1's stay in the chain ends (a
// chain end, or its goal inside the chain), e1 where a2's does; so corridors holding an agent's start or goal are
// covered (its start may lie inside the segment, its goal be an end of it). A chain may be a loop hanging off one
// cell (both its ends that cell; its segments must not end there at both ends); a ring of degree-2 cells alone has
// no ends and no corridor.
//
// The split. With lower bounds on arrival times under each agent's constraints,
//   t1  <= the earliest time a1 can be at e2,      t1' <= the same by a path whose first arrival at e2 does not
//   t2  <= the earliest time a2 can be at e1,      t2' <=   come from the interior (a bypass), and likewise for a2,
// the children are
//   side 0:  Range(a1, e2, [0, T1]),  T1 = min(t2 + k, t1' - 1): a1 is not at e2 until a2 can have crossed;
//   side 1:  Range(a2, e1, [0, T2]),  T2 = min(t1 + k, t2' - 1).
// Sound: take a solution in which a1's first visit to e2, at u1, is <= T1 and a2's to e1, at u2, is <= T2. As
// u1 < t1', a1 arrives at e2 from the interior, which it entered from e1 (or where it started); so does a2 from e2.
// In a chain no agent passes another: if their stays in the segment overlap in time, their order along the segment
// flips (a1 behind a2 when the stays begin, ahead when one of them ends), and at some step they meet at a cell or
// swap - a conflict. (Both may not start inside the segment with a1 ahead: Corridors::find() refuses that case.) So
// one stay ends before the other begins: a1 is at e2 before a2 enters from e2, and a2 needs k more steps, u2 > u1 + k
// >= t1 + k >= T2; or the other way round, u1 > u2 + k >= t2 + k >= T1. Either contradicts the choice of the
// solution, so every solution obeys one side. Any lower bounds make a sound split; exact ones (space-time searches
// under the agents' constraints, earliest_arrival() below) make it strong. Length constraints are left out of those
// searches (a relaxation: still lower bounds), and an edge constraint never forbids a wait there.
//
// Usefulness. Each side must forbid its agent's current path (a1 is at e2 by T1, a2 at e1 by T2), or the child would
// repeat its parent. When it does not, the conflict is split and classified as a plain one (resolve() says nullopt).
//
// Classification (classify_corridor): side 0 raises a1's cost iff every cost-minimal path of a1 (its MDD) is at e2
// at some time in [0, T1], and side 1 likewise for a2: cardinal, semi-cardinal or non-cardinal as for a plain
// conflict. O0 orders corridor conflicts after target ones and before plain ones within a class (o0_key).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <unordered_map>
#include <vector>

#include "core/conflict.hpp"
#include "core/constraints.hpp"
#include "core/ct_node.hpp"
#include "core/deadline.hpp"
#include "core/grid.hpp"
#include "low_level/mdd.hpp"
#include "reasoning/reasoning.hpp"

namespace mlcbs {

// The segment of a corridor conflict (cells).
struct CorridorSegment {
  int e1, e2;      // a1 crosses towards e2, a2 towards e1
  int next_to_e1;  // c_1: the interior cell next to e1
  int next_to_e2;  // c_{k-1}: the interior cell next to e2
  int length;      // k >= 2: the moves from e1 to e2
};

struct CorridorSplit {
  CorridorSegment segment;
  Constraint side[2];  // Range(a1, e2, [0, T1]) and Range(a2, e1, [0, T2])
};

// BFS distance tables to a cell, optionally without one move into it. Thread-safe; bounded (emptied when full).
class DistanceCache {
 public:
  DistanceCache(const Grid& grid, std::size_t max_cells) : grid_(grid), max_cells_(max_cells) {}
  // Distances from every cell to `target` by moves never going from `banned_from` to `target` (-1: none banned);
  // Grid::kUnreachable where there is no such way.
  std::shared_ptr<const std::vector<int>> get(int target, int banned_from);

 private:
  const Grid& grid_;
  std::mutex mutex_;
  std::size_t max_cells_, stored_cells_ = 0;
  std::unordered_map<std::uint64_t, std::shared_ptr<const std::vector<int>>> tables_;
};

// Earliest arrivals (earliest_arrival() below) already computed, by the agent's start, the target, the ban and the
// agent's constraint set: they depend on nothing else, and a conflict's agents keep their constraints over many
// nodes and conflicts. An entry answers any bound up to the one it was computed with, and beyond it when the
// arrival was found. Thread-safe; bounded (emptied when full).
class ArrivalMemo {
 public:
  // The earliest arrival by `bound` (bound + 1: none), the stored one if it answers, else compute(bound)'s, stored.
  int get(const ConstraintSetPtr& constraints, int start, int target, int banned_from, int bound,
          const std::function<int(int)>& compute);

 private:
  struct Entry {
    ConstraintSetPtr constraints;
    int start, target, banned_from, bound, arrival;
  };
  std::mutex mutex_;
  std::unordered_map<std::uint64_t, Entry> entries_;
};

// The chains of degree-2 cells of a grid (built once) and the reasoning on them. Thread-safe; shared by a search,
// its WDG sub-searches and the lookahead threads.
class Corridors {
 public:
  explicit Corridors(const Grid& grid);

  // The segment of a vertex or edge conflict between these paths of c.a1 and c.a2, when its cell (or one of its
  // edge's cells) lies in a chain and the agents' stays in the chain there run in opposite directions; from the
  // paths alone.
  std::optional<CorridorSegment> find(const Conflict& c, const Path& p1, const Path& p2) const;
  // Marks c as a corridor conflict (Reasoning::Corridor) when it is a plain vertex or edge conflict for which find()
  // has a segment between these paths.
  void mark(Conflict& c, const Path& p1, const Path& p2) const;
  // The split of a marked conflict at a node where the agents' states are s1 (of c.a1) and s2 (of c.a2); nullopt
  // when it would not forbid both current paths (the conflict is then split as a plain one). Polls the deadline.
  std::optional<CorridorSplit> resolve(const Conflict& c, const AgentState& s1, const AgentState& s2,
                                       const Deadline& deadline);
  // The split on segment `seg` (any two cells e1, e2 with k moves between them that the proof above covers), as
  // resolve() computes it for the segment find() gives.
  std::optional<CorridorSplit> split_on(const CorridorSegment& seg, const Conflict& c, const AgentState& s1,
                                        const AgentState& s2, const Deadline& deadline);

  // Number of cells in chains (for tests).
  int chain_cells() const;

 private:
  const Grid& grid_;
  std::vector<int> chain_of_;  // per cell: the chain of a degree-2 cell, -1 for other cells
  std::vector<int> index_of_;  // per cell: its index in its chain (1 .. length - 1)
  std::vector<std::vector<int>> chains_;  // cells c_0 .. c_L; c_0 and c_L are not of degree 2; empty for a ring
  DistanceCache distances_;
  ArrivalMemo arrivals_;
};

// The earliest time at which an agent at `start` at time 0 can be at `target`, moving and waiting under the vertex,
// edge, vertex-from and range constraints of `table` (length constraints are ignored, and an edge constraint never
// forbids a wait: a relaxation, so the result is a lower bound on every path that obeys the table), never moving
// from `banned_from` into `target` (-1: no such ban). `to_target` must be admissible distances to `target` under the
// ban (DistanceCache::get). Returns bound + 1 when the agent cannot be there by `bound`.
int earliest_arrival(const Grid& grid, int start, int target, int banned_from, const ConstraintTable& table,
                     const std::vector<int>& to_target, int bound, const Deadline& deadline);

// Cardinal, SemiCardinal or NonCardinal (see above), from the MDDs of a1 and a2 at their current costs.
Cardinality classify_corridor(const CorridorSplit& split, const Mdd& mdd1, const Mdd& mdd2);

// Splits already computed at one search's nodes, keyed by the two agents' state versions (AgentState::version)
// and the conflict: a conflict is classified once and split twice, usually with the same states. Thread-safe.
class CorridorMemo {
 public:
  // The split of c at these states: the stored one, else compute()'s, stored.
  std::optional<CorridorSplit> get(const Conflict& c, const AgentState& s1, const AgentState& s2,
                                   const std::function<std::optional<CorridorSplit>()>& compute);

 private:
  struct Key {
    std::uint64_t v1, v2;
    int a1, a2, kind, loc1, loc2, t;
    bool operator==(const Key& o) const {
      return v1 == o.v1 && v2 == o.v2 && a1 == o.a1 && a2 == o.a2 && kind == o.kind && loc1 == o.loc1 &&
             loc2 == o.loc2 && t == o.t;
    }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };
  std::mutex mutex_;
  std::unordered_map<Key, std::optional<CorridorSplit>, KeyHash> entries_;
};

// The module (reasoning.hpp). It gives a conflict up, at a node, when resolve() has no split there; the conflict is
// marked again where its agents' constraints differ.
class CorridorReasoning : public ReasoningModule {
 public:
  explicit CorridorReasoning(const Grid& grid);   // with its own chains
  explicit CorridorReasoning(Corridors& shared);  // with an enclosing search's
  void mark(std::vector<Conflict>& conflicts, std::size_t from, const PathOf& path_of) const override;
  void reclassify(Conflict& c, const Path& p1, const Path& p2) const override;
  bool classify(Conflict& c, const View& view, const MddOf& mdd_of, const Deadline& deadline) override;
  std::optional<ConstraintList> split(const Conflict& c, int side, const View& view, const Deadline& deadline,
                                      Profiler& profiler) override;
  // Shares the chains (built once per grid), not the memo (keyed by this search's state versions).
  std::unique_ptr<ReasoningModule> for_sub_search() const override;

 private:
  std::optional<CorridorSplit> resolve(const Conflict& c, const View& view, const Deadline& deadline);

  std::unique_ptr<Corridors> own_corridors_;
  Corridors& corridors_;
  CorridorMemo memo_;
};

}  // namespace mlcbs
