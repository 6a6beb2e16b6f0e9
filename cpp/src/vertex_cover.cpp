#include "mlcbs/vertex_cover.hpp"

#include <algorithm>
#include <numeric>
#include <unordered_map>

namespace mlcbs {

namespace {

// One connected component with local vertex ids 0..n-1 and a dense weight matrix.
class ComponentCover {
 public:
  ComponentCover(int n, const std::vector<WeightedEdge>& edges, const Deadline* deadline)
      : n_(n), w_(n * n, 0), x_(n, -1), deadline_(deadline) {
    for (const auto& e : edges) {
      w_[e.a * n + e.b] = std::max(w_[e.a * n + e.b], e.weight);
      w_[e.b * n + e.a] = w_[e.a * n + e.b];
    }
    // Branch on high-degree vertices first: they settle the most edges.
    order_.resize(n);
    std::iota(order_.begin(), order_.end(), 0);
    std::vector<int> degree(n, 0);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) degree[i] += w_[i * n + j] > 0;
    std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) { return degree[a] > degree[b]; });
  }

  int solve(std::uint64_t budget, bool& exhausted) {
    budget_ = budget;
    best_ = 0;
    for (int i = 0; i < n_; ++i) {  // upper bound: every vertex takes its heaviest edge
      int m = 0;
      for (int j = 0; j < n_; ++j) m = std::max(m, w_[i * n_ + j]);
      best_ += m;
    }
    const int root_bound = lower_bound(0);
    search(0, 0);
    exhausted = budget_ == 0;
    return exhausted ? root_bound : best_;
  }

 private:
  // What vertex v must at least take, given the values of the vertices already fixed.
  int need(int v) const {
    int m = 0;
    for (int j = 0; j < n_; ++j)
      if (x_[j] >= 0) m = std::max(m, w_[v * n_ + j] - x_[j]);
    return m;
  }

  // Admissible bound for the unfixed vertices order_[depth..]: each pays its need, and a greedy matching of
  // disjoint unfixed edges adds what an edge requires beyond its endpoints' needs.
  int lower_bound(int depth) const {
    std::vector<int> needs(n_, 0);
    std::vector<char> used(n_, 0);
    int bound = 0;
    for (int d = depth; d < n_; ++d) bound += needs[order_[d]] = need(order_[d]);
    for (int d = depth; d < n_; ++d) {
      const int a = order_[d];
      if (used[a]) continue;
      int best_gain = 0, partner = -1;
      for (int e = d + 1; e < n_; ++e) {
        const int b = order_[e];
        const int gain = w_[a * n_ + b] - needs[a] - needs[b];
        if (!used[b] && gain > best_gain) best_gain = gain, partner = b;
      }
      if (partner >= 0) {
        used[a] = used[partner] = 1;
        bound += best_gain;
      }
    }
    return bound;
  }

  void search(int depth, int sum) {
    if (budget_ == 0) return;
    --budget_;
    if (deadline_ != nullptr && (budget_ & 255) == 0) deadline_->check();
    if (depth == n_) {
      best_ = std::min(best_, sum);
      return;
    }
    if (sum + lower_bound(depth) >= best_) return;
    const int v = order_[depth];
    int hi = 0;
    for (int j = 0; j < n_; ++j) hi = std::max(hi, w_[v * n_ + j]);
    for (int value = need(v); value <= hi; ++value) {
      x_[v] = value;
      search(depth + 1, sum + value);
    }
    x_[v] = -1;
  }

  int n_;
  std::vector<int> w_, x_, order_;
  int best_ = 0;
  std::uint64_t budget_ = 0;
  const Deadline* deadline_;
};

}  // namespace

int min_weighted_vertex_cover(const std::vector<WeightedEdge>& edges, std::uint64_t node_budget,
                              const Deadline* deadline) {
  // Connected components by union-find over the endpoints that carry positive weight.
  std::unordered_map<int, int> local;
  std::vector<WeightedEdge> positive;
  for (const auto& e : edges)
    if (e.weight > 0) {
      positive.push_back(e);
      local.emplace(e.a, static_cast<int>(local.size()));
      local.emplace(e.b, static_cast<int>(local.size()));
    }
  const int n = static_cast<int>(local.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& e : positive) parent[find(local[e.a])] = find(local[e.b]);
  std::unordered_map<int, std::vector<int>> members;  // root -> local ids
  for (int v = 0; v < n; ++v) members[find(v)].push_back(v);
  int total = 0;
  for (auto& [root, vs] : members) {
    std::unordered_map<int, int> index;
    for (int i = 0; i < static_cast<int>(vs.size()); ++i) index[vs[i]] = i;
    std::vector<WeightedEdge> mine;
    for (const auto& e : positive)
      if (find(local[e.a]) == root) mine.push_back({index[local[e.a]], index[local[e.b]], e.weight});
    bool exhausted = false;
    total += ComponentCover(static_cast<int>(vs.size()), mine, deadline).solve(node_budget, exhausted);
  }
  return total;
}

}  // namespace mlcbs
