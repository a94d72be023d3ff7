#pragma once

#include "bt/core/condition_node.hpp"
#include "bt/core/ports.hpp"

namespace talon::nodes {

/// SUCCESS while a balloon worth engaging is in view: a belief not believed popped,
/// with fewer than max_attempts approaches, seen in min_consecutive frames in a row.
class BalloonInView : public bt::ConditionNode {
 public:
  static constexpr std::string_view kDescription =
      "A confirmed balloon, not believed popped, is in view.";
  static bt::PortList Ports();
  BalloonInView(std::string name, const bt::NodeConfig& config);

 private:
  bool Check() override;

  bt::Input<int> min_consecutive_;
  bt::Input<int> max_attempts_;
  bt::Input<double> verify_beyond_m_;
};

}  // namespace talon::nodes
