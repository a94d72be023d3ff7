#include "sim/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <string>

#include "sim/scenario_error.hpp"

namespace talon::sim {
namespace {

const std::string kDefault = std::string(TALON_SOURCE_DIR) + "/sim/scenarios/mbzirc2020.xml";

// Parses xml and returns the ScenarioError's message ("" if it loaded).
std::string ErrorOf(const std::string& xml) {
  try {
    ParseScenario(xml, "test.xml");
  } catch (const ScenarioError& error) {
    return error.what();
  }
  return "";
}

TEST(ScenarioLoader, DefaultScenarioHasFiveBalloonsAndGustyWind) {
  const Scenario s = LoadScenario(kDefault);
  EXPECT_EQ(s.name, "mbzirc2020");
  ASSERT_EQ(s.balloons.size(), 5u);
  EXPECT_DOUBLE_EQ(s.wind.mean_speed_mps, 3.0);
  EXPECT_GT(s.wind.gust_std_mps, 0.0);
  EXPECT_DOUBLE_EQ(s.step_s, 0.002);
  ASSERT_EQ(s.uavs.size(), 1u);
  EXPECT_EQ(s.uavs[0].cameras.size(), 2u);
  for (const BalloonSpec& b : s.balloons) {
    EXPECT_TRUE(s.arena.Contains(b.p_W_base, 8.0));
    EXPECT_GE(b.height_m, 2.2);
    EXPECT_LE(b.height_m, 4.0);
    EXPECT_DOUBLE_EQ(b.diameter_m, 0.45);
  }
}

TEST(ScenarioLoader, SeedPlacesTheBalloons) {
  const Scenario a = LoadScenario(kDefault, 1);
  const Scenario b = LoadScenario(kDefault, 1);
  const Scenario c = LoadScenario(kDefault, 2);
  EXPECT_EQ(a.seed, 1u);
  EXPECT_EQ(a.balloons[0].p_W_base, b.balloons[0].p_W_base);
  EXPECT_NE(a.balloons[0].p_W_base, c.balloons[0].p_W_base);
}

TEST(ScenarioLoader, ListedBalloonsAndFaults) {
  const Scenario s = ParseScenario(R"(<scenario seed="3">
    <balloons>
      <balloon x_m="50" y_m="20" height_m="3" colour="red"/>
      <balloon x_m="60" y_m="10" diameter_m="0.6" colour="#0000ff"/>
    </balloons>
    <uav name="a" x_m="5" y_m="18" count="2"/>
    <faults>
      <uav_failure uav="a2" time_s="100"/>
      <camera_dropout uav="a1" camera="forward" start_s="10" duration_s="2"/>
      <gnss_noise uav="a1" start_s="5" scale="3"/>
    </faults>
  </scenario>)",
                                   "inline.xml");
  ASSERT_EQ(s.balloons.size(), 2u);
  EXPECT_EQ(s.balloons[0].colour, (Colour{200, 30, 30}));
  EXPECT_EQ(s.balloons[1].colour, (Colour{0, 0, 255}));
  EXPECT_DOUBLE_EQ(s.balloons[1].diameter_m, 0.6);
  ASSERT_EQ(s.uavs.size(), 2u);
  EXPECT_EQ(s.uavs[1].name, "a2");
  EXPECT_DOUBLE_EQ(s.uavs[1].p_WB.y(), 21.0);
  ASSERT_EQ(s.faults.uav_failures.size(), 1u);
  EXPECT_EQ(s.faults.uav_failures[0].uav_index, 1);
  EXPECT_EQ(s.faults.camera_dropouts.size(), 1u);
  EXPECT_DOUBLE_EQ(s.faults.gnss_degradations[0].noise_scale, 3.0);
}

TEST(ScenarioLoader, UnknownElementNamesFileLineAndNearest) {
  const std::string message =
      ErrorOf("<scenario>\n  <uav/>\n  <baloons count=\"3\"/>\n</scenario>");
  EXPECT_NE(message.find("test.xml:3:"), std::string::npos) << message;
  EXPECT_NE(message.find("<baloons>"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean <balloons>"), std::string::npos) << message;
}

TEST(ScenarioLoader, UnknownAttributeNamesTheNearest) {
  const std::string message = ErrorOf("<scenario>\n<uav yaw=\"3\"/>\n</scenario>");
  EXPECT_NE(message.find("test.xml:2:"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'yaw_deg'"), std::string::npos) << message;
}

TEST(ScenarioLoader, NegativeDiameterIsRejected) {
  const std::string message = ErrorOf(
      "<scenario>\n<uav/>\n<balloons>\n<balloon x_m=\"50\" y_m=\"20\" diameter_m=\"-0.4\"/>\n"
      "</balloons>\n</scenario>");
  EXPECT_NE(message.find("test.xml:4:"), std::string::npos) << message;
  EXPECT_NE(message.find("diameter_m=\"-0.4\""), std::string::npos) << message;
  EXPECT_NE(message.find("out of range"), std::string::npos) << message;
}

TEST(ScenarioLoader, BalloonOutsideTheArenaIsRejected) {
  const std::string message = ErrorOf(
      "<scenario>\n<uav/>\n<balloons>\n\n<balloon x_m=\"150\" y_m=\"20\"/>\n</balloons>\n"
      "</scenario>");
  EXPECT_NE(message.find("test.xml:5:"), std::string::npos) << message;
  EXPECT_NE(message.find("outside the arena"), std::string::npos) << message;
}

TEST(ScenarioLoader, OtherBadValues) {
  EXPECT_NE(ErrorOf("<scenario step_ms=\"10\"><uav/></scenario>").find("step_ms"),
            std::string::npos);
  EXPECT_NE(ErrorOf("<scenario><uav x_m=\"abc\"/></scenario>").find("is not a number"),
            std::string::npos);
  EXPECT_NE(ErrorOf("<scenario><uav/><balloons><balloon x_m=\"50\" y_m=\"20\" height_m=\"6\"/>"
                    "</balloons></scenario>")
                .find("below 5 m"),
            std::string::npos);
  EXPECT_NE(ErrorOf("<scenario></scenario>").find("no <uav>"), std::string::npos);
  EXPECT_NE(ErrorOf("<scenario><uav/><faults><uav_failure uav=\"uav2\"/></faults></scenario>")
                .find("did you mean 'uav'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("<scenario><uav/><balloons colour=\"grean\"/></scenario>").find("not a colour"),
            std::string::npos);
  EXPECT_NE(ErrorOf("<scenario><uav/><balloons count=\"400\" min_separation_m=\"10\"/></scenario>")
                .find("cannot place"),
            std::string::npos);
  EXPECT_NE(ErrorOf("<scenario>\n<uav/>\n<oops").find("not well-formed"), std::string::npos);
  EXPECT_NE(ErrorOf("<world/>").find("<scenario>"), std::string::npos);
}

TEST(ScenarioLoader, MissingFileIsAScenarioError) {
  EXPECT_THROW(LoadScenario("/nonexistent/scenario.xml"), ScenarioError);
}

}  // namespace
}  // namespace talon::sim

namespace talon::sim {
namespace {

TEST(ScenarioLoader, CommsReadInSiUnits) {
  const Scenario scenario = ParseScenario(
      "<scenario><uav/><comms latency_ms=\"120\" jitter_ms=\"30\" loss=\"0.1\"/></scenario>",
      "test.xml");
  EXPECT_DOUBLE_EQ(scenario.comms.latency_s, 0.12);
  EXPECT_DOUBLE_EQ(scenario.comms.jitter_s, 0.03);
  EXPECT_DOUBLE_EQ(scenario.comms.loss, 0.1);
}

TEST(ScenarioLoader, CommsLossAboveOneIsRefused) {
  EXPECT_THROW(ParseScenario("<scenario><uav/><comms loss=\"1.5\"/></scenario>", "test.xml"),
               ScenarioError);
}

}  // namespace
}  // namespace talon::sim
