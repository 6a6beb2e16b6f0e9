#pragma once
// The conflict features (features.hpp) of the node being expanded, computed from its NodeView once, when a selector
// or a recorder first asks for them.
#include <functional>
#include <utility>

#include <Eigen/Dense>

#include "mlcbs/conflict_selector.hpp"
#include "mlcbs/node_view.hpp"

namespace mlcbs {

class NodeFeatures : public FeatureSource {
 public:
  // `before` runs once before the features are computed: the search completes the node's pair weights there, which
  // feature 67 reads (after a bypass some pairs may be new), only when the features are needed.
  NodeFeatures(const NodeView& node, std::function<void()> before) : node_(node), before_(std::move(before)) {}
  const Eigen::MatrixXd& raw();  // one row per conflict, unnormalised
  const Eigen::MatrixXd& normalized() override;

 private:
  const NodeView& node_;
  std::function<void()> before_;
  bool computed_ = false;
  Eigen::MatrixXd raw_, normalized_;
};

}  // namespace mlcbs
