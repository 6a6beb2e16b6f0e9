#include "heuristics/cluster_bound.hpp"

#include <algorithm>
#include <limits>
#include <memory>

namespace mlcbs {

namespace {

// Past this many joint states a pruning is skipped (the pair is then taken as compatible: the bound stays
// admissible, only weaker).
constexpr std::size_t kMaxProductStates = 1 << 17;
// Prunings memoised, and bytes of node sets they hold, before the memo starts afresh.
constexpr std::size_t kMaxMemo = 1 << 16, kMaxMemoBytes = std::size_t(64) << 20;

int sum_of_costs(const std::vector<int>& agents, const std::vector<const AgentState*>& view) {
  int sum = 0;
  for (int a : agents) sum += view[a]->cost();
  return sum;
}

bool path_alive(const Mdd& mdd, const std::vector<char>& alive, const Path& path) {
  for (int t = 0; t <= mdd.cost(); ++t) {
    const int node = mdd.node_at(t, cell_at(path, t));
    if (node < 0 || !alive[node]) return false;
  }
  return true;
}

// Where the agents' current paths are: who is at a cell at a time (before resting at its goal), and who rests at a
// cell from when on. The steps are grouped by cell and ordered by time (a counting sort), so a question is a binary
// search in one short run of memory.
class Occupancy {
 public:
  explicit Occupancy(const std::vector<const AgentState*>& view) {
    int cells = 0, longest = 0;
    for (const AgentState* s : view) {
      for (int v : s->path) cells = std::max(cells, v + 1);
      longest = std::max(longest, static_cast<int>(s->path.size()));
    }
    begin_.assign(static_cast<std::size_t>(cells) + 1, 0);
    resting_.assign(static_cast<std::size_t>(cells), Step{-1, 0});
    for (const AgentState* s : view) {
      for (std::size_t t = 0; t + 1 < s->path.size(); ++t) ++begin_[static_cast<std::size_t>(s->path[t]) + 1];
      resting_[s->path.back()] = {s->agent, static_cast<int>(s->path.size()) - 1};  // goals are distinct
    }
    for (int c = 0; c < cells; ++c) begin_[c + 1] += begin_[c];
    steps_.resize(begin_.back());
    std::vector<int> next(begin_.begin(), begin_.end() - 1);
    for (int t = 0; t + 1 < longest; ++t)  // time outermost: each cell's steps come out in time order
      for (const AgentState* s : view)
        if (t + 1 < static_cast<int>(s->path.size())) steps_[next[s->path[t]]++] = {s->agent, t};
  }
  // Calls f(b) for every agent b other than `self` at `cell` at time t.
  template <class F>
  void at(int cell, int t, int self, F&& f) const {
    if (cell >= static_cast<int>(resting_.size())) return;
    const auto end = steps_.begin() + begin_[cell + 1];
    for (auto it = std::lower_bound(steps_.begin() + begin_[cell], end, t,
                                    [](const Step& step, int time) { return step.time < time; });
         it != end && it->time == t; ++it)
      if (it->agent != self) f(it->agent);
    const Step& rest = resting_[cell];
    if (rest.agent >= 0 && rest.agent != self && t >= rest.time) f(rest.agent);
  }
  // Calls f(b) for every agent b other than `self` at `cell` at some time after t (b's rest there included).
  template <class F>
  void after(int cell, int t, int self, F&& f) const {
    if (cell >= static_cast<int>(resting_.size())) return;
    for (int i = begin_[cell]; i < begin_[cell + 1]; ++i)
      if (steps_[i].agent != self && steps_[i].time > t) f(steps_[i].agent);
    const Step& rest = resting_[cell];
    if (rest.agent >= 0 && rest.agent != self && rest.time > t) f(rest.agent);
  }

 private:
  struct Step {
    int agent, time;
  };
  std::vector<int> begin_;     // per cell: its steps (before resting) are steps_[begin_[cell], begin_[cell + 1])
  std::vector<Step> steps_;
  std::vector<Step> resting_;  // per cell: the agent resting there from when on (agent -1: none)
};

// The path of `agent` through the alive nodes of its MDD in conflict with the fewest steps of the other agents'
// current paths, and the agents it is in conflict with (sorted).
struct Alternative {
  Path path;
  std::vector<int> conflicting;
};

Alternative fewest_conflicts_path(const Mdd& mdd, const std::vector<char>& alive, int agent,
                                  const std::vector<const AgentState*>& view, const Occupancy& others) {
  // The agents a step into node `to` at time t (from node `from`, -1 at t = 0) is in conflict with.
  auto step = [&](int from, int to, int t, auto&& f) {
    others.at(mdd.loc(to), t, agent, f);
    if (from >= 0 && mdd.loc(from) != mdd.loc(to))  // swaps: an agent moving to -> from meanwhile
      others.at(mdd.loc(to), t - 1, agent, [&](int b) {
        if (cell_at(view[b]->path, t) == mdd.loc(from)) f(b);
      });
  };
  // A step into node `to` at t conflicts with the agents at its cell then (whatever the parent) and swaps with those
  // at its cell at t - 1 that move to the parent's: both looked up once per node, not once per edge.
  constexpr int kNone = std::numeric_limits<int>::max(), kUnseen = -1;
  std::vector<int> at_cell(mdd.num_nodes(), kUnseen);
  std::vector<std::vector<int>> there_before(mdd.num_nodes());
  auto count = [&](int from, int to, int t) {
    if (at_cell[to] == kUnseen) {
      at_cell[to] = 0;
      others.at(mdd.loc(to), t, agent, [&](int) { ++at_cell[to]; });
      if (t > 0) others.at(mdd.loc(to), t - 1, agent, [&](int b) { there_before[to].push_back(b); });
    }
    int n = at_cell[to];
    if (from >= 0 && mdd.loc(from) != mdd.loc(to))
      for (int b : there_before[to]) n += cell_at(view[b]->path, t) == mdd.loc(from);
    return n;
  };
  std::vector<int> best(mdd.num_nodes(), kNone), parent(mdd.num_nodes(), -1);
  const int root = mdd.level_begin(0);
  best[root] = count(-1, root, 0);
  for (int t = 0; t < mdd.cost(); ++t)
    for (int n = mdd.level_begin(t); n < mdd.level_end(t); ++n) {
      if (best[n] == kNone) continue;
      for (const int* c = mdd.children_begin(n); c != mdd.children_end(n); ++c) {
        if (!alive[*c]) continue;
        const int through = best[n] + count(n, *c, t + 1);
        if (through < best[*c]) {
          best[*c] = through;
          parent[*c] = n;
        }
      }
    }
  Alternative out;
  out.path.resize(mdd.cost() + 1);
  std::vector<char> seen(view.size(), 0);
  auto note = [&](int b) {
    if (!seen[b]) out.conflicting.push_back(b);
    seen[b] = 1;
  };
  int n = mdd.level_begin(mdd.cost());
  for (int t = mdd.cost(); t >= 0; n = parent[n], --t) {
    out.path[t] = mdd.loc(n);
    step(t > 0 ? parent[n] : -1, n, t, note);
  }
  // Visits of its goal after its arrival: the same for every path of the MDD.
  others.after(out.path.back(), mdd.cost(), agent, note);
  std::sort(out.conflicting.begin(), out.conflicting.end());
  return out;
}

}  // namespace

bool ClusterBound::keep_compatible(const std::shared_ptr<const Mdd>& a, Alive& alive,
                                   const std::shared_ptr<const Mdd>& b, const Deadline& deadline) {
  const std::uint64_t key = (reinterpret_cast<std::uintptr_t>(a.get()) * 0x9E3779B97F4A7C15ULL) ^
                            (reinterpret_cast<std::uintptr_t>(b.get()) * 0xC2B2AE3D27D4EB4FULL) ^ alive.id;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (auto bucket = memo_.find(key); bucket != memo_.end())
      for (const Pruning& p : bucket->second)
        if (p.a == a && p.b == b && p.from == alive.id) {
          alive = p.kept;
          return p.pruned;
        }
  }
  std::vector<char> nodes = *alive.nodes;
  const bool pruned = mdd_keep_compatible(*a, nodes, *b, kMaxProductStates, &deadline);
  const std::lock_guard<std::mutex> lock(mutex_);
  Pruning p{a, b, alive.id, alive, pruned};
  if (pruned) p.kept = {std::make_shared<const std::vector<char>>(std::move(nodes)), next_id_++};
  if (memo_size_ >= kMaxMemo || memo_bytes_ >= kMaxMemoBytes) {  // bounded memory: start afresh
    memo_.clear();
    memo_size_ = memo_bytes_ = 0;
  }
  ++memo_size_;
  if (pruned) memo_bytes_ += p.kept.nodes->size();
  alive = p.kept;
  memo_[key].push_back(std::move(p));
  return pruned;
}

int ClusterBound::group_cost(const std::vector<int>& agents, const std::vector<const AgentState*>& view,
                             const Heuristic::SolveGroup& solve_group) {
  std::uint64_t key = 0;
  for (int a : agents) key = (key * 0x100000001b3ULL) ^ view[a]->constraints->hash() ^ static_cast<std::uint64_t>(a);
  auto same = [&](const Group& g) {
    if (g.agents != agents) return false;
    for (std::size_t i = 0; i < agents.size(); ++i)
      if (!g.constraints[i]->same_as(*view[agents[i]]->constraints)) return false;
    return true;
  };
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (auto bucket = groups_.find(key); bucket != groups_.end())
      for (const Group& g : bucket->second)
        if (same(g)) return g.cost;
  }
  Group group{agents, {}, solve_group(agents)};
  for (int a : agents) group.constraints.push_back(view[a]->constraints);
  const std::lock_guard<std::mutex> lock(mutex_);
  if (groups_.size() >= kMaxMemo) groups_.clear();  // bounded memory: start afresh
  groups_[key].push_back(group);
  return group.cost;
}

int ClusterBound::evaluate(CTNode& node, const std::vector<const AgentState*>& view, std::vector<char>& covered,
                           const Heuristic::MddOf& mdd_of, const Heuristic::SolveGroup& solve_group,
                           const Deadline& deadline) {
  const int k = static_cast<int>(view.size());
  int bound = 0;
  node.clusters.clear();
  // The conflict graph, without repeated edges, and each agent's number of neighbours not covered.
  std::vector<std::vector<int>> neighbours(k);
  for (const Conflict& c : node.conflicts) {
    neighbours[c.a1].push_back(c.a2);
    neighbours[c.a2].push_back(c.a1);
  }
  std::vector<int> open_degree(k, 0);
  for (auto& n : neighbours) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  for (int a = 0; a < k; ++a)
    for (int b : neighbours[a]) open_degree[a] += !covered[b];
  auto take = [&](std::shared_ptr<const AgentCluster> cluster) {
    for (int a : cluster->agents) {
      covered[a] = 1;
      for (int b : neighbours[a]) --open_degree[b];
    }
    bound += cluster->extra;
    node.clusters.push_back(std::move(cluster));
  };
  if (node.parent != nullptr)
    for (const auto& cluster : node.parent->clusters) {
      bool holds = true;
      for (std::size_t i = 0; i < cluster->agents.size() && holds; ++i)
        holds = !covered[cluster->agents[i]] && view[cluster->agents[i]]->cost() == cluster->costs[i];
      if (!holds) continue;
      take(cluster);
    }
  std::unique_ptr<Occupancy> occupancy;  // made on first need
  std::vector<char> tried(k, 0);
  while (true) {
    // The agent with the most conflicts among those left.
    int chosen = -1, most = 0;
    for (int a = 0; a < k; ++a)
      if (!covered[a] && !tried[a] && open_degree[a] > most) most = open_degree[chosen = a];
    if (chosen < 0) break;
    tried[chosen] = 1;
    // Prune its MDD by the agents it is in conflict with; when its path is pruned away, by those its fewest-
    // conflicts path left is in conflict with (each agent once).
    const auto mdd = mdd_of(chosen);
    // A single path is pruned away by one agent only if the two are dependent (with DG's and WDG's weights, then
    // covered): skipped.
    if (mdd->num_nodes() == static_cast<std::size_t>(mdd->cost()) + 1) continue;
    Alive alive{std::make_shared<const std::vector<char>>(mdd->num_nodes(), 1), 0};
    std::vector<char> pruned_by(k, 0);
    pruned_by[chosen] = 1;
    std::vector<int> members{chosen}, to_prune = neighbours[chosen];
    Path path = view[chosen]->path;
    bool found = false;
    while (!to_prune.empty() && !found) {
      bool path_pruned = false;
      for (int other : to_prune) {
        if (covered[other] || pruned_by[other]) continue;
        pruned_by[other] = 1;
        if (!keep_compatible(mdd, alive, mdd_of(other), deadline)) continue;
        members.push_back(other);
        if (!(*alive.nodes)[mdd->level_begin(0)]) {
          found = true;
          break;
        }
        if (!path_alive(*mdd, *alive.nodes, path)) {
          path_pruned = true;
          break;
        }
      }
      if (found || !path_pruned) break;
      deadline.check();
      if (occupancy == nullptr) occupancy = std::make_unique<Occupancy>(view);
      Alternative alternative = fewest_conflicts_path(*mdd, *alive.nodes, chosen, view, *occupancy);
      path = std::move(alternative.path);
      to_prune = std::move(alternative.conflicting);
    }
    if (!found) continue;
    // No path of `chosen` is compatible with all of `members`: they cannot all keep their costs.
    std::sort(members.begin(), members.end());
    auto cluster = std::make_shared<AgentCluster>();
    cluster->agents = members;
    for (int a : members) cluster->costs.push_back(view[a]->cost());
    cluster->extra = std::max(1, group_cost(members, view, solve_group) - sum_of_costs(members, view));
    take(std::move(cluster));
  }
  return bound;
}

}  // namespace mlcbs
