#pragma once
// Pseudo-corridor reasoning (the generalized corridor reasoning of Li, Harabor, Stuckey and Koenig, "Pairwise
// Symmetry Reasoning for Multi-Agent Path Finding Search", AIJ 2021). Two agents meeting head-on in the open, each
// on its only shortest way, collide once per plain split: a vertex constraint makes one wait or step aside, and they
// meet again a step later, so a plain split repeats as many times as the detour is long, doubling the CT each time.
//
// The head-on conflicts. An edge conflict (a1 moves u -> v while a2 moves v -> u), or a vertex conflict at c at t
// where a1 goes x -> c -> y while a2 goes y -> c -> x. Its segment is one move long (CorridorSegment, k = 1):
// e1 = u, e2 = v for the edge conflict; e1 = c, e2 = y for the vertex conflict (a2 arrives at c from y at t, a1 at
// y from c at t + 1).
//
// The split is the corridor split on that segment (corridor_reasoning.hpp): Range(a1, e2, [0, T1]) and
// Range(a2, e1, [0, T2]), T1 = min(t2 + 1, t1' - 1), T2 = min(t1 + 1, t2' - 1), t' the earliest arrivals by a last
// move other than over the segment. The corridor proof needs no condition on the cells when k = 1: a segment of one
// move has no interior. If a1's first visit u1 to e2 is at most T1 < t1', it moves e1 -> e2 at u1; likewise a2
// moves e2 -> e1 at its first visit u2 <= T2. If |u1 - u2| <= 1 the two meet: a swap (u1 = u2), both at e1 at
// u1 - 1 (u2 = u1 - 1), or both at e2 at u1 (u1 = u2 - 1). Otherwise u1 >= u2 + 2 > t2 + 1 >= T1, or the
// reverse: either way one side holds in every solution.
//
// Classification as for a corridor (classify_corridor). The module takes a head-on conflict only where its class is
// at least the plain split's: a range constraint on one cell is weaker than a vertex constraint where the agent's
// cost-minimal paths all pass the conflict but not all the next cell; elsewhere the conflict stays plain.
#include <memory>
#include <optional>
#include <vector>

#include "reasoning/corridor_reasoning.hpp"

namespace mlcbs {

// The one-move segment of a head-on conflict between these paths of c.a1 and c.a2 (above); nullopt for any other.
std::optional<CorridorSegment> head_on_segment(const Conflict& c, const Path& p1, const Path& p2);

// The module (reasoning.hpp). It marks the head-on conflicts that no module before it (target, corridor) took, and
// gives one up, at a node, when its split there is not useful or weaker than the plain one.
class PseudoCorridorReasoning : public ReasoningModule {
 public:
  explicit PseudoCorridorReasoning(const Grid& grid);
  void mark(std::vector<Conflict>& conflicts, std::size_t from, const PathOf& path_of) const override;
  void reclassify(Conflict& c, const Path& p1, const Path& p2) const override;
  bool classify(Conflict& c, const View& view, const MddOf& mdd_of, const Deadline& deadline) override;
  std::optional<ConstraintList> split(const Conflict& c, int side, const View& view, const Deadline& deadline,
                                      Profiler& profiler) override;
  // None: in a 2-agent WDG sub-search its range searches cost more than the sub-search's few nodes they save.
  std::unique_ptr<ReasoningModule> for_sub_search() const override;

 private:
  std::optional<CorridorSplit> resolve(const Conflict& c, const View& view, const Deadline& deadline);

  Corridors corridors_;  // for its distance tables and corridor splits
  CorridorMemo memo_;
};

}  // namespace mlcbs
