#include "low_level/safe_intervals.hpp"

#include <algorithm>

namespace mlcbs {

SafeIntervalSearch::SafeIntervalSearch(const Grid& grid)
    : grid_(grid), closing_(grid), first_interval_(grid.num_cells(), -1), interval_count_(grid.num_cells(), 0) {}

void SafeIntervalSearch::start_call(const PathRequest& r) {
  request_ = &r;
  for (int cell : built_cells_) first_interval_[cell] = -1;
  built_cells_.clear();
  intervals_.clear();
  hard_ = r.constraints->vertex_states();
  std::sort(hard_.begin(), hard_.end());
  hard_first_.clear();
  edge_times_ = r.constraints->edge_times();
  std::sort(edge_times_.begin(), edge_times_.end());
  edge_times_.erase(std::unique(edge_times_.begin(), edge_times_.end()), edge_times_.end());
  for (std::size_t i = hard_.size(); i-- > 0;)  // each cell's first entry last, so that it stays
    hard_first_.set(static_cast<std::uint64_t>(hard_[i].first), static_cast<int>(i));
  nodes_.clear();
  open_.clear();
  labels_.clear();
  last_label_.clear();
}

std::pair<int, int> SafeIntervalSearch::intervals_of(int loc) {
  if (first_interval_[loc] >= 0) return {first_interval_[loc], first_interval_[loc] + interval_count_[loc]};
  const PathRequest& r = *request_;
  const ConstraintTable& ct = *r.constraints;
  // The times at which what the cell holds may change: vertex constraints (a blocked step), the cell closing for
  // good, other agents arriving, leaving or starting to rest there.
  events_.assign(1, 0);
  const int hard_count = static_cast<int>(hard_.size());
  const int hard_begin = hard_first_.get(static_cast<std::uint64_t>(loc), -1);
  for (int i = hard_begin; i >= 0 && i < hard_count && hard_[i].first == loc; ++i) {
    events_.push_back(hard_[i].second);
    events_.push_back(hard_[i].second + 1);
  }
  for (const auto& [cell, from] : ct.closed_from())
    if (cell == loc) events_.push_back(from);
  // The table forbids a wait where it forbids the move to the left neighbour (move_key() encodes both alike),
  // and so do the space-time A* and the MDDs; such a time starts an interval that waiting cannot enter.
  for (int t : edge_times_)
    if (ct.blocks_move(loc, loc, t)) events_.push_back(t);
  if (r.avoid != nullptr) {
    for (int s : r.avoid->visit_times(loc)) {
      events_.push_back(s);
      events_.push_back(s + 1);
    }
    if (r.avoid->rest_from(loc) != ConflictAvoidanceTable::kNever) events_.push_back(r.avoid->rest_from(loc));
  }
  std::sort(events_.begin(), events_.end());
  events_.erase(std::unique(events_.begin(), events_.end()), events_.end());
  const int first = static_cast<int>(intervals_.size());
  for (std::size_t i = 0; i < events_.size(); ++i) {
    const int lo = events_[i], hi = i + 1 < events_.size() ? events_[i + 1] - 1 : kForever;
    if (ct.blocks_vertex(loc, lo)) continue;  // one constrained step, or closed from here on
    const int wait = r.avoid != nullptr ? r.avoid->step_conflicts(loc, loc, lo, r.own_old_path) : 0;
    const bool waited_into = lo > 0 && !ct.blocks_vertex(loc, lo - 1) && !ct.blocks_move(loc, loc, lo);
    const bool same = static_cast<int>(intervals_.size()) > first && waited_into && intervals_.back().wait == wait;
    if (same) intervals_.back().hi = hi;  // nothing changed at lo
    else intervals_.push_back({lo, hi, wait, waited_into});
  }
  first_interval_[loc] = first;
  interval_count_[loc] = static_cast<int>(intervals_.size()) - first;
  built_cells_.push_back(loc);
  return {first, static_cast<int>(intervals_.size())};
}

bool SafeIntervalSearch::dominated(const Node& n, int wait, bool goal_by_move) {
  const std::uint64_t key = vertex_key(n.loc, n.interval);
  const int head = last_label_.get(key, -1);
  for (int i = head; i >= 0; i = labels_[i].next) {
    const Label& l = labels_[i];
    // The label's arrival waits to n's time for `wait` conflicts per step. At a goal that must be entered by a
    // move, an arrival by waiting cannot end the path, so it stands only for arrivals at its own time.
    const bool waits_there = goal_by_move ? l.t == n.t && (l.moved || !n.moved) : l.t <= n.t;
    if (waits_there && l.conflicts + wait * (n.t - l.t) <= n.conflicts) return true;
  }
  labels_.push_back({n.t, n.conflicts, n.moved, head});
  last_label_.set(key, static_cast<int>(labels_.size()) - 1);
  return false;
}

Path SafeIntervalSearch::find_path(const PathRequest& r, const Deadline& deadline) {
  start_call(r);
  const Worse worse;
  const std::vector<int>& h = *r.distance_to_goal;
  const ConstraintTable& ct = *r.constraints;
  const bool extended = ct.extended();
  if (extended) closing_.reset(ct, r.goal, h);
  const bool closing = extended && closing_.active();
  auto distance = [&](int loc, int t) { return closing ? closing_.at(loc, t) : h[loc]; };
  const int start_distance = distance(r.start, 0);
  if (start_distance >= Grid::kUnreachable || ct.blocks_vertex(r.start, 0)) return {};
  if (extended && (ct.infeasible() || start_distance > ct.latest_arrival())) return {};
  const int holding = ct.goal_holding_time();
  const int latest_arrival = ct.latest_arrival();
  const bool by_move = extended && ct.arrival_by_move();
  // From this time on no constraint and no other agent's move remains: arriving later gains nothing.
  const int settled = std::max(ct.latest_time(), r.avoid != nullptr ? r.avoid->horizon() : 0) + 1;

  auto push = [&](int loc, int interval, int t, int conflicts, int parent, bool moved, bool terminal) {
    const int left = terminal ? 0 : distance(loc, t);
    const int f = terminal ? t : t + std::max(left, holding - t);
    nodes_.push_back({loc, interval, t, conflicts, parent, moved, terminal});
    open_.push_back({f, conflicts, left, t, static_cast<int>(nodes_.size()) - 1});
    std::push_heap(open_.begin(), open_.end(), worse);
    ++generated_;
  };
  // Whether (loc, t) can still reach the goal in time.
  auto viable = [&](int loc, int t) {
    const int left = distance(loc, t);
    return left < Grid::kUnreachable && !(extended && t + left > latest_arrival);
  };
  intervals_of(r.start);
  push(r.start, 0, 0, 0, -1, true, false);  // the start's first interval begins at 0: it is free then

  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), worse);
    const Entry e = open_.back();
    open_.pop_back();
    const Node n = nodes_[e.node];
    if (n.terminal) {
      Path path(n.t + 1);
      for (int i = e.node; i >= 0; i = nodes_[i].parent) {
        const Node& x = nodes_[i];
        path[x.t] = x.loc;
        if (x.parent >= 0)
          for (int t = nodes_[x.parent].t; t < x.t; ++t) path[t] = nodes_[x.parent].loc;  // waits before the step
      }
      return path;
    }
    const int first = intervals_of(n.loc).first;
    const Interval here = intervals_[first + n.interval];
    if (dominated(n, here.wait, by_move && n.loc == r.goal)) continue;
    if ((++expanded_ & 1023) == 0) deadline.check();

    // Rest at the goal from the earliest time allowed, waiting there until then.
    if (n.loc == r.goal) {
      const int rest = by_move ? (n.moved && n.t >= holding ? n.t : -1) : std::max(n.t, holding);
      if (rest >= 0 && rest <= latest_arrival && rest <= here.hi) {
        const int resting = r.avoid != nullptr ? r.avoid->resting_conflicts(r.goal, rest, r.own_old_path) : 0;
        push(n.loc, n.interval, rest, n.conflicts + here.wait * (rest - n.t) + resting, e.node, n.moved, true);
      }
    }
    // Wait into the cell's next interval when no constraint separates them (other agents come or go).
    if (here.hi != kForever && n.interval + 1 < interval_count_[n.loc]) {
      const Interval next = intervals_[first + n.interval + 1];
      if (next.lo == here.hi + 1 && next.waited_into && viable(n.loc, next.lo))
        push(n.loc, n.interval + 1, next.lo, n.conflicts + here.wait * (here.hi - n.t) + next.wait, e.node, false,
             false);
    }
    // Move to a neighbour, arriving in each of its intervals that the wait here reaches: at the earliest time the
    // move is allowed, and also at the latest when waiting here is cheaper than waiting there.
    const int last_arrival = here.hi == kForever ? kForever : here.hi + 1;
    for (const int* nb = grid_.neighbours_begin(n.loc); nb != grid_.neighbours_end(n.loc); ++nb) {
      const int to = *nb;
      auto move = [&](int j, int t) {
        if (!viable(to, t)) return;
        const int step = r.avoid != nullptr ? r.avoid->step_conflicts(n.loc, to, t, r.own_old_path) : 0;
        push(to, j, t, n.conflicts + here.wait * (t - 1 - n.t) + step, e.node, true, false);
      };
      const auto [begin, end] = intervals_of(to);
      for (int j = begin; j < end; ++j) {
        const Interval there = intervals_[j];
        if (there.hi < n.t + 1) continue;
        if (there.lo > last_arrival) break;
        const int lo = std::max(n.t + 1, there.lo), hi = std::min(there.hi, last_arrival);
        int earliest = lo;
        while (earliest <= hi && ct.blocks_move(n.loc, to, earliest)) ++earliest;
        if (earliest > hi) continue;
        move(j - begin, earliest);
        if (by_move && to == r.goal && earliest < holding && holding <= hi) {
          // The path ends with this move: the earliest arrival allowed to end it.
          int end_move = holding;
          while (end_move <= hi && ct.blocks_move(n.loc, to, end_move)) ++end_move;
          if (end_move <= hi) move(j - begin, end_move);
        }
        if (here.wait < there.wait) {
          int latest = hi == kForever ? std::max(earliest, settled) : hi;
          while (latest > earliest && ct.blocks_move(n.loc, to, latest)) --latest;
          if (latest > earliest) move(j - begin, latest);
        }
      }
    }
  }
  return {};
}

}  // namespace mlcbs
