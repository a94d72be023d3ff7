#pragma once

#include <cstdint>

#include "bt/core/ports.hpp"
#include "bt/core/stateful_action_node.hpp"

namespace talon::nodes {

/// Holds still facing the target's recorded position and looks at it for `frames` camera
/// frames with that spot in the image. SUCCESS if a balloon was there in at most
/// max_seen_frames of them (the pop is confirmed); FAILURE as soon as it is seen in more
/// (it survived: retry), or after timeout_s, and at once when the spike's tip never came
/// within max_tip_miss_m of the target since its latest approach began (it vanished from the
/// view, it was not popped).
class ConfirmPopped : public bt::StatefulActionNode {
 public:
  static constexpr std::string_view kDescription =
      "Look at the target's spot for a number of frames; SUCCESS if no balloon is there and the "
      "spike's tip came near it.";
  static bt::PortList Ports();
  ConfirmPopped(std::string name, const bt::NodeConfig& config);

 private:
  bt::NodeStatus OnStart() override;
  bt::NodeStatus OnRunning() override;
  void OnHalted() override {}

  bt::Input<int> target_;
  bt::Input<int> frames_;
  bt::Input<int> max_seen_frames_;
  bt::Input<double> gate_m_;
  bt::Input<double> gate_height_m_;
  bt::Input<bool> use_depth_;
  bt::Input<double> max_tip_miss_m_;
  bt::Input<double> timeout_s_;
  std::int64_t last_frame_ = 0;
  int looked_ = 0;
  int seen_ = 0;
  double give_up_s_ = 0.0;
};

}  // namespace talon::nodes
