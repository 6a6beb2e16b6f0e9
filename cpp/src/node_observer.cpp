#include "mlcbs/node_observer.hpp"

#include "mlcbs/oracle.hpp"

namespace mlcbs {

void report_selection(NodeObserver& observer, const NodeView& node, Lookahead& lookahead, NodeFeatures& features,
                      std::size_t chosen) {
  const CTNode& n = node.node;
  const std::vector<double> scores = o1_scores(n.conflicts.size(), lookahead);
  const NodeObservation observation{n.id,     n.depth, n.g, n.h, &n.conflicts, &features.raw(), &features.normalized(),
                                    &scores,  chosen,  &node};
  observer.observe(observation);
}

}  // namespace mlcbs
