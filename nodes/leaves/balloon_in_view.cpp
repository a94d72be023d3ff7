#include "nodes/leaves/balloon_in_view.hpp"

#include "bt/core/port_info.hpp"
#include "nodes/leaves/mission_leaf.hpp"

namespace talon::nodes {

bt::PortList BalloonInView::Ports() {
  return {bt::InputPort<int>("min_consecutive", "3", "frames a balloon must be seen in a row")
              .AtLeast(1),
          bt::InputPort<int>("max_attempts", "6", "balloons approached this often are ignored")
              .AtLeast(1),
          bt::InputPort<double>("verify_beyond_m", "9.0",
                                "a balloon further than this counts only once its place is "
                                "verified: by the depth camera, or by sightings from places "
                                "apart (parallax)")
              .Positive()};
}

BalloonInView::BalloonInView(std::string name, const bt::NodeConfig& config)
    : ConditionNode(std::move(name), config),
      min_consecutive_(config, "min_consecutive"),
      max_attempts_(config, "max_attempts"),
      verify_beyond_m_(config, "verify_beyond_m") {}

bool BalloonInView::Check() {
  return MissionOf(*this)
      .EngageableInView(min_consecutive_.Get(), max_attempts_.Get(), verify_beyond_m_.Get())
      .has_value();
}

}  // namespace talon::nodes
