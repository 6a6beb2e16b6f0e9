#include "mlcbs/ct_node.hpp"

namespace mlcbs {

std::vector<const Path*> collect_paths(const CTNode& node, int num_agents) {
  std::vector<const Path*> paths(num_agents, nullptr);
  int missing = num_agents;
  for (const CTNode* n = &node; n != nullptr && missing > 0; n = n->parent)
    for (const auto& [agent, path] : n->new_paths)
      if (paths[agent] == nullptr) {
        paths[agent] = &path;
        --missing;
      }
  return paths;
}

ConstraintTable collect_constraints(const CTNode& node, int agent, int width, int goal) {
  ConstraintTable table(width, goal);
  for (const CTNode* n = &node; n != nullptr; n = n->parent)
    for (const Constraint& c : n->constraints)
      if (c.agent == agent) table.add(c);
  return table;
}

}  // namespace mlcbs
