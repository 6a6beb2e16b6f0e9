#pragma once
// Vertex and edge constraints, and the per-agent table the low level queries.
#include <cstdint>
#include <vector>

#include "mlcbs/flat_map.hpp"

namespace mlcbs {

enum class ConstraintKind : std::uint8_t { Vertex, Edge };

struct Constraint {
  int agent;
  ConstraintKind kind;
  int loc;   // Vertex: the forbidden cell. Edge: the cell the agent may not leave ...
  int loc2;  // Edge: ... towards this cell, arriving at time t. Vertex: -1.
  int t;
  bool operator==(const Constraint& o) const {
    return agent == o.agent && kind == o.kind && loc == o.loc && loc2 == o.loc2 && t == o.t;
  }
};

// Keys that pack a (cell, time) or a (move, time) into one integer. A move is encoded by its origin and its
// direction, derived from the cell difference (width first, so that width-1 maps stay unambiguous).
inline std::uint64_t vertex_key(int loc, int t) {
  return (static_cast<std::uint64_t>(t) << 32) | static_cast<std::uint32_t>(loc);
}
inline std::uint64_t move_key(int from, int to, int t, int width) {
  const int d = to - from;
  const std::uint64_t dir = d == width ? 2 : d == -width ? 0 : d == 1 ? 1 : 3;
  return (static_cast<std::uint64_t>(t) << 34) | (static_cast<std::uint64_t>(static_cast<std::uint32_t>(from)) << 2) | dir;
}

// The constraints of one agent, in a form the space-time search can query in O(1).
class ConstraintTable {
 public:
  ConstraintTable(int width, int goal) : width_(width), goal_(goal) {}
  void add(const Constraint& c);

  bool blocks_vertex(int loc, int t) const { return at_time(vertex_times_, t) && vertex_.contains(vertex_key(loc, t)); }
  bool blocks_move(int from, int to, int t) const {
    return at_time(move_times_, t) && move_.contains(move_key(from, to, t, width_));
  }
  // The earliest time from which the agent may rest at its goal forever (after the last vertex constraint there).
  int goal_holding_time() const { return last_goal_constraint_ + 1; }
  // The largest time step of any constraint (-1 when there are none).
  int latest_time() const { return latest_; }

 private:
  // Whether bit t is set: the times at which some constraint of the kind exists. The low level asks about every
  // step it generates, and most times have no constraint, so most questions end here without a hash probe.
  static bool at_time(const std::vector<std::uint64_t>& bits, int t) {
    const auto word = static_cast<std::size_t>(t) >> 6;
    return word < bits.size() && (bits[word] >> (t & 63) & 1);
  }
  static void mark_time(std::vector<std::uint64_t>& bits, int t);

  int width_, goal_;
  int last_goal_constraint_ = -1, latest_ = -1;
  FlatMap vertex_, move_;  // keys only
  std::vector<std::uint64_t> vertex_times_, move_times_;
};

}  // namespace mlcbs
