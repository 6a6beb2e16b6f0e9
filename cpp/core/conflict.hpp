#pragma once
// Conflicts between two agents' paths and the constraints that resolve them.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/constraints.hpp"
#include "core/solution.hpp"

namespace mlcbs {

enum class ConflictKind : std::uint8_t {
  Vertex,  // both agents at loc1 at time t
  Edge,    // a1 moves loc1 -> loc2 while a2 moves loc2 -> loc1, arriving at time t
  Target,  // a1 has arrived at its goal loc1 (t >= its cost) and a2 is there at time t
};

// Whether resolving the conflict raises the cost of both children, one, or neither (Boyarski et al. 2015).
enum class Cardinality : std::uint8_t { Unknown, Cardinal, SemiCardinal, NonCardinal };
// The class of a split whose children raise a1's cost (`first`) and a2's (`second`).
inline Cardinality cardinality_of(bool first, bool second) {
  return first && second ? Cardinality::Cardinal : first || second ? Cardinality::SemiCardinal : Cardinality::NonCardinal;
}

// How a conflict is split, i.e. which module says what its children's constraints are:
//   None:   by one vertex or edge constraint per child (resolving_constraint below);
//   Target: a Target conflict split by length constraints (target_reasoning.hpp);
//   Corridor: a vertex or edge conflict of two agents crossing a corridor in opposite directions, split by range
//             constraints (corridor_reasoning.hpp). Marked from the paths alone; when the agents' constraints make
//             the range split no better than the plain one, it is split (and classified) as a plain conflict.
//   Rectangle: a Vertex conflict split by barrier constraints (rectangle_reasoning.hpp), which it carries.
//   Area: a Vertex conflict split by vertex constraints on each agent's exits from an area the agents' MDDs share
//         in time (area_reasoning.hpp), which it carries.
//   PseudoCorridor: a head-on vertex or edge conflict anywhere, split by the range constraints of a corridor one
//                   move long (pseudo_corridor_reasoning.hpp).
enum class Reasoning : std::uint8_t { None, Target, Corridor, Rectangle, Area, PseudoCorridor };

// What one child of a conflict adds: one or more constraints, on one or several agents. Side 0 is the child in
// which a1 gives way, side 1 the one in which a2 does (and possibly others). A split is sound when every
// solution of the parent satisfies the constraints of at least one child. The child replans every agent whose
// path breaks one of its new constraints; the others keep their paths (still cost-minimal).
using ConstraintList = std::vector<Constraint>;

// What a reasoning module keeps with a conflict it marked, for its split (a rectangle's barrier constraints): each
// module derives its own.
struct ReasoningPayload {
  virtual ~ReasoningPayload() = default;
};

struct Conflict {
  int a1, a2;
  ConflictKind kind;
  int loc1, loc2;  // loc2 = -1 unless Edge
  int t;
  Cardinality cardinality = Cardinality::Unknown;
  Reasoning reasoning = Reasoning::None;
  // Set by the module that marked it when it classifies the conflict, read only while it is so marked: the size of
  // the symmetry it found (a corridor's length in moves, a rectangle's area in cells; a feature of schema 2), and
  // what its split needs (null when it needs nothing kept).
  int symmetry_size = 0;
  std::shared_ptr<const ReasoningPayload> payload = nullptr;
};

// Appends every conflict between agents a1 and a2 in time order (for Target, a1 is the resting agent).
void find_conflicts(int a1, const Path& p1, int a2, const Path& p2, std::vector<Conflict>& out);

// The constraint that forbids side `side` (0: a1, 1: a2) its part in the conflict: the split of a conflict
// without reasoning (Reasoning::None). A Target conflict is then split as the vertex conflict it is.
Constraint resolving_constraint(const Conflict& c, int side);

// A lower bound on how much child `side` of that split raises the node's g, known before its low-level search
// (`a1_cost`: a1's cost at the node), or none. With one, the search may build the child only when it is popped.
// Side 0 of a Target conflict keeps a1 off its goal at t, so a1 arrives at t + 1 or later: often far above the
// node's f, a child the search may never pop, whose low-level search runs through a plateau of waiting states.
std::optional<int> plain_split_rise(const Conflict& c, int side, int a1_cost);

}  // namespace mlcbs
