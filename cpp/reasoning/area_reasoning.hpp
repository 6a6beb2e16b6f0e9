#pragma once
// Area reasoning: barrier splits proposed from where two agents' MDDs overlap in time, and proved by a product
// search of the MDDs. It takes the conflicts rectangle reasoning leaves plain: two agents whose cost-minimal paths
// share an area of any shape (bounded by walls, a room narrowing into a corridor) at the same time steps, so that
// every pair of their paths collides somewhere in it, each collision a non-cardinal vertex conflict of its own.
// After Li et al.'s generalized rectangles (AIJ 2021), which find such areas by their perimeters; here the area
// only proposes the barriers and the MDDs decide whether they are sound.
//
// The argument, with which this implementation was written (its own, from the definitions; see also the tests).
// Take a vertex conflict <a1, a2, v, t> and the agents' MDDs M1, M2 at their costs c1, c2 under the node's
// constraints.
//  - The area. A cell is "timed" in M_i when M_i has exactly one node there (at level T_i(cell)). The area A is the
//    4-connected component of v among the cells timed in both MDDs at the same level, T1 = T2 (v is: both paths are
//    there at t).
//  - The barriers. X_i holds M_i's exits from A: its nodes in A with a child outside A, and its goal node if in A.
//    The node's path of agent i crosses v, so it passes X_i: each child breaks its agent's path.
//  - Sound when no pair of M1 and M2 prefixes, one ending in X1 and the other able to go on to X2 in M2 (or the
//    reverse), is conflict-free up to the earlier of the two (checked by a search of the MDDs' product, below).
//    Suppose conflict-free paths P1, P2 of any costs, satisfying the node's constraints, pass X1 at t1 and X2 at t2,
//    t1 <= t2. A state of X_i is a node of M_i, so P_i up to it followed by an M_i path from it is a path of cost c_i
//    that satisfies its constraints (every kind is a condition on a time step, or on the path's end, which is the
//    MDD path's): an M_i path. So P1 up to t1 is an M1 prefix into X1 and P2 up to t1 an M2 prefix that goes on to
//    X2 at t2, conflict-free: the pair the search rules out. Every solution below the node thus keeps out of X1 or
//    out of X2, and the two children, a1 kept out of X1 and a2 out of X2, lose none.
//  - The area's shape does not enter the proof: a poor proposal is merely refused. The shape makes it likely to
//    hold: each agent enters the area on one side and leaves on another, and where those sides alternate around its
//    boundary the paths must cross inside it, at one cell at one time.
//  - Used when its class is better than the vertex conflict's: cardinal when X_i cuts every path of M_i (its cost
//    must rise), semi-cardinal when one does. Computed exactly on the MDDs.
//
// Candidates: the semi- and non-cardinal Vertex conflicts between two travelling agents (not Target conflicts) that
// rectangle reasoning leaves plain (it runs first). MDDs of more than kMaxMddNodes nodes are not tried, and the
// product search stops past kMaxProductStates states (area_reasoning.cpp): the conflict then stays plain.
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "core/conflict.hpp"
#include "core/grid.hpp"
#include "core/solution.hpp"
#include "low_level/mdd.hpp"
#include "reasoning/reasoning.hpp"

namespace mlcbs {

struct AreaConflict : ReasoningPayload {
  int area;                                  // cells in A
  std::array<ConstraintList, 2> barriers;    // Vertex constraints: side 0 keeps a1 off X1, side 1 a2 off X2
  Cardinality cardinality;
};

// The proposal for vertex conflict `c`: the area's size and each MDD's exits from it (one flag per node); none when
// v is not timed alike in both MDDs, the area is a single cell or outgrows kMaxAreaCells (area_reasoning.cpp).
struct AreaProposal {
  int area;
  std::vector<char> exits1, exits2;
};
std::optional<AreaProposal> propose_area(const Grid& grid, const Conflict& c, const Mdd& mdd1, const Mdd& mdd2);

// The area split of vertex conflict `c` from the agents' paths and MDDs at their costs and constraints; null when
// there is no proposal, its proof fails or stops, or its class is no better than `plain`.
std::shared_ptr<const AreaConflict> find_area_split(const Grid& grid, const Conflict& c, const Path& p1,
                                                    const Path& p2, const Mdd& mdd1, const Mdd& mdd2,
                                                    Cardinality plain);

// The proof: whether no conflict-free pair of prefixes of the two MDDs reaches a marked node of `in1` (one flag per
// node of mdd1) while the other can still reach one of `in2`, or the reverse. False too when the search passes
// `max_states` product states.
bool barriers_exclusive(const Mdd& mdd1, const std::vector<char>& in1, const Mdd& mdd2, const std::vector<char>& in2,
                        std::size_t max_states);

// The module (reasoning.hpp): marks nothing when conflicts are found; it upgrades the candidates (above) when they
// are classified, and drops an inherited split at every classification, as rectangle reasoning does.
class AreaReasoning : public ReasoningModule {
 public:
  explicit AreaReasoning(const Grid& grid) : ReasoningModule(Reasoning::Area), grid_(grid) {}
  void mark(std::vector<Conflict>&, std::size_t, const PathOf&) const override {}
  bool classify(Conflict& c, const View& view, const MddOf& mdd_of, const Deadline& deadline) override;
  bool upgrades() const override { return true; }
  void upgrade(Conflict& c, const Path& p1, const Path& p2, const Mdd& mdd1, const Mdd& mdd2) const override;
  std::optional<ConstraintList> split(const Conflict& c, int side, const View& view, const Deadline& deadline,
                                      Profiler& profiler) override;
  std::unique_ptr<ReasoningModule> for_sub_search() const override;

 private:
  const Grid& grid_;
};

}  // namespace mlcbs
