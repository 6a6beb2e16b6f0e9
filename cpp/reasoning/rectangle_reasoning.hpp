#pragma once
// Generalized rectangle reasoning (Li, Harabor, Stuckey, Ma and Koenig, "Symmetry-Breaking Constraints for Grid-Based
// Multi-Agent Path Finding", AAAI 2019; Li, Gange, Harabor, Stuckey, Ma and Koenig, "New Techniques for Pairwise
// Symmetry Breaking in Multi-Agent Path Finding", ICAPS 2020; Li et al., "Pairwise Symmetry Reasoning for Multi-Agent
// Path Finding Search", AIJ 2021). Two agents crossing an open area have many equally short paths, and every pair of
// them collides somewhere in a rectangle: vertex splits remove one collision at a time. A rectangle split removes them
// all: one child forbids a1 the rectangle's exit side, the other forbids a2 its own exit side, by barrier constraints.
//
// The argument, with which this implementation was written (its own, from the definitions; see also the tests).
// Take the vertex conflict <a1, a2, v, t> and one of the four diagonal directions (sx, sy) in {-1, 1}^2; write
// x' = sx * x, y' = sy * y and phi(cell, time) = time - x' - y'. One step of any path changes x' + y' by at most 1,
// so phi never decreases along a path, and it stays constant exactly while the path moves by +x' or +y' (no waits,
// no step back). Both agents are at v at t: their phi there is the same value tau, the conflict's "layer".
//  - Anchors. s_i, at time T_i <= t on agent i's path, is an anchor when phi(s_i, T_i) = tau (the path moves
//    monotonically from s_i to v) and the agent's MDD has a single cell at level T_i (every cost-minimal path under
//    its constraints is at s_i at T_i).
//  - The rectangle, for a1 crossing "horizontally" and a2 "vertically" (the other assignment is symmetric):
//    anchors with s1.x' <= s2.x' and s2.y' <= s1.y'; Rs = (X0, Y0) = (s2.x', s1.y'), and any Rg = (X1, Y1) with
//    X1 >= X0, Y1 >= Y0. a1's barrier B1 is the column X1 for y' in [Y0, Y1], a2's barrier B2 the row Y1 for x' in
//    [X0, X1], each cell at its time in the layer (tau + x' + y'), and -- the generalisation -- only those states
//    that are nodes of the agent's MDD at a time >= its anchor's time.
//  - Sound: every pair of conflict-free paths P1, P2 (any costs, satisfying the node's constraints) satisfies B1 or
//    B2. Suppose P1 is at a state (b, tb) of B1. (b, tb) is a node of a1's MDD, so P1 up to tb followed by an MDD
//    path from (b, tb) is a path of a1's cost c1 that satisfies its constraints (every kind is a condition on a time
//    step, or on the path's end, which is the MDD path's): it is an MDD path, at s1 at T1 <= tb. So P1 is at s1 at
//    T1 and at b at tb, both with phi = tau: in between it moves monotonically, from s1 (left of or on the column X0,
//    in the rows [Y0, Y1]) to b (on the column X1, in those rows): it crosses the rectangle from its left side to its
//    right side inside the layer. Likewise P2 crosses it from the top side to the bottom side. Two 4-connected
//    monotone crossings of a rectangle, one left to right and one top to bottom, share a cell; both are there at
//    its layer time: a vertex conflict. So P1 and P2 cannot both break their barriers.
//  - Nothing in that argument needs the agents to start or end at the rectangle's corners, to be Manhattan-optimal
//    outside it, or the rectangle to be free of obstacles (a blocked cell is no MDD node): the generalised rectangle.
//    Rg only decides which states the barriers hold: it is chosen, among the agents' later anchors (MDD singletons in
//    the layer after t, and v itself) g1, g2, as (min(g1.x', g2.x'), min(g1.y', g2.y')), the largest first by class
//    and area.
//  - Verified entries. The anchors serve one purpose: every path of a1 that breaks B1 is, up to B1, an MDD path,
//    and passes a state of the layer on the rectangle's left (x' <= X0, y' in [Y0, Y1]); of a2 likewise above it
//    (y' <= Y0, x' in [X0, X1]). When the MDDs have no singleton there, positions of the agents' paths in the layer
//    can stand for s1 and s2, and that property is checked on the MDDs instead: no MDD path of a1 reaches B1 without
//    such a state (every_path_passes), nor of a2 B2. The crossing argument is then the same.
//  - A rectangle is used only when both barriers exclude the node's paths (the children make progress) and its class
//    is at least the vertex conflict's: cardinal when each barrier cuts every path of its agent's MDD (its cost must
//    rise), semi-cardinal when one does, non-cardinal otherwise. Computed exactly on the MDDs.
//
// Candidates: the semi-cardinal and non-cardinal Vertex conflicts between two agents that are both still travelling
// (not Target conflicts), as CBSH2-RTC does. The symmetry shows as a non-cardinal vertex conflict -- both MDDs are
// wide at t -- whose rectangle is cardinal. A cardinal vertex conflict's own split raises both costs already; upgrading
// those too doubled the CT nodes on the brute-force cases of the tests (3,035 against 1,588 over the random cases of
// test_solver_small.py with CBSH2-WDG), and restricting the reasoning to cardinal and semi-cardinal vertex conflicts
// gained nothing on the crossings (378 CT nodes against 375 without reasoning; 291 with the semi and non-cardinal ones).
//
// O0 order (o0_key in conflict_selector.hpp): by class first, then target and corridor conflicts, then the others --
// rectangle conflicts among them, by time. A rectangle's place comes from its class, which it raises where it matters
// (a non-cardinal vertex conflict whose rectangle is cardinal joins the cardinal ones). Measured against two
// alternatives on 36 instances of the frontier suite (30 s, before corridor reasoning; CT nodes summed over the
// instances all three solve, 22 without target reasoning and 28 with): rectangle conflicts after target ones and
// before the others of their class, 351,116 and 156,738 nodes; before target ones, 351,116 and 155,242; with the
// others (this order), 317,356 and 149,105.
#include <array>
#include <cstdlib>
#include <memory>

#include "core/conflict.hpp"
#include "core/grid.hpp"
#include "core/solution.hpp"
#include "low_level/mdd.hpp"
#include "reasoning/reasoning.hpp"

namespace mlcbs {

struct RectangleConflict : ReasoningPayload {
  // The rectangle in grid coordinates: Rs, the corner on the agents' entry sides, and Rg, on their exit sides.
  int rs_x, rs_y, rg_x, rg_y;
  int area() const { return (std::abs(rg_x - rs_x) + 1) * (std::abs(rg_y - rs_y) + 1); }
  // The constraints of each child: barriers[0] on a1 (side 0, a1 gives way), barriers[1] on a2. Each is one or more
  // Barrier constraints (a barrier with holes where a cell is no MDD node is several).
  std::array<ConstraintList, 2> barriers;
  Cardinality cardinality;  // of the rectangle split (see above)
  bool verified_entry = false;  // its starts are path positions whose entry the MDDs confirmed (see above)
};

// The rectangle conflict behind vertex conflict `c` (kind Vertex, t before both agents' costs), given the agents'
// paths and their MDDs at their current costs and constraints; `plain` is the vertex conflict's own class. Null
// when there is none, or none whose class is at least `plain`.
std::shared_ptr<const RectangleConflict> find_rectangle(const Grid& grid, const Conflict& c, const Path& p1,
                                                        const Path& p2, const Mdd& mdd1, const Mdd& mdd2,
                                                        Cardinality plain);

// Whether no path of the MDD avoids the given barrier constraints (then they raise the agent's cost), counting the
// rest at the goal after its cost.
bool mdd_cut_by(const Mdd& mdd, const ConstraintList& barriers, int width);

// The constraints of child `side` of a rectangle-reasoned conflict.
inline const RectangleConflict& rectangle_of(const Conflict& c) { return static_cast<const RectangleConflict&>(*c.payload); }
inline const ConstraintList& rectangle_split(const Conflict& c, int side) { return rectangle_of(c).barriers.at(side); }

// The module (reasoning.hpp): marks nothing when conflicts are found; it upgrades the candidates (above) when they are
// classified, with the MDDs. A rectangle is found afresh at every classification: an inherited one may be stale (an
// agent's constraints grew), so classify() drops it and the conflict is classified as a plain one again.
class RectangleReasoning : public ReasoningModule {
 public:
  explicit RectangleReasoning(const Grid& grid) : ReasoningModule(Reasoning::Rectangle), grid_(grid) {}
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
