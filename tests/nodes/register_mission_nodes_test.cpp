// Every registered mission leaf's defaults satisfy its ports' constraints (NodeFactory would
// refuse them; this names the port if one ever does), and the checks the leaves made when
// ticked are now constraints that `talon check` reports before a flight.
#include "nodes/register_mission_nodes.hpp"

#include <gtest/gtest.h>

#include <string>

#include "bt/core/node_factory.hpp"
#include "bt/xml/tree_loader.hpp"

namespace talon::nodes {
namespace {

TEST(MissionNodes, EveryDefaultSatisfiesItsPortsConstraint) {
  bt::NodeFactory factory;
  ASSERT_NO_THROW(RegisterMissionNodes(factory));
  int constrained = 0;
  for (const bt::NodeManifest* manifest : factory.Manifests()) {
    for (const bt::PortInfo& port : manifest->ports) {
      EXPECT_EQ(bt::DefaultViolation(port), "") << manifest->registration_id << "." << port.name;
      constrained += port.constraint.empty() ? 0 : 1;
    }
  }
  // The leaves do declare constraints (a registration that lost them would pass the loop).
  EXPECT_GT(constrained, 30);
}

TEST(MissionNodes, ANegativeSpeedIsALoadErrorNotAFaultMinutesIntoAFlight) {
  bt::NodeFactory factory;
  RegisterMissionNodes(factory);
  try {
    bt::TreeLoader(factory).LoadText(R"(<root BTCPP_format="4">
<BehaviorTree ID="Main">
  <ChangeCourse name="toward" target="{target}" speed_m_s="-2"/>
</BehaviorTree>
</root>)",
                                     {}, "mission.xml");
    ADD_FAILURE() << "loaded";
  } catch (const bt::LoadError& error) {
    EXPECT_EQ(std::string(error.what()),
              "mission.xml:3:49: error: port 'speed_m_s' of ChangeCourse 'toward' must be > 0, "
              "got -2");
  }
}

}  // namespace
}  // namespace talon::nodes
