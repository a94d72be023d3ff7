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

TEST(ScenarioLoader, DefaultScenarioHasFiveBalloonsAndAGustyWindDrawnFromTheSeed) {
  const Scenario s = LoadScenario(kDefault);
  EXPECT_EQ(s.name, "mbzirc2020");
  ASSERT_EQ(s.balloons.size(), 5u);
  // The wind, the gusts, the sun and the poles' stiffness are drawn (see the file's comment).
  EXPECT_GE(s.wind.mean_speed_m_s, 1.0);
  EXPECT_LE(s.wind.mean_speed_m_s, 5.0);
  EXPECT_GE(s.wind.gust_std_m_s, 0.5);
  EXPECT_LE(s.wind.gust_std_m_s, 1.5);
  EXPECT_EQ(s.drawn.size(), 6u);
  EXPECT_NE(LoadScenario(kDefault, 2).wind.mean_speed_m_s,
            LoadScenario(kDefault, 3).wind.mean_speed_m_s);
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

namespace talon::sim {
namespace {

TEST(ScenarioLoader, CameraFlawsAreOnByDefaultAndReadInSiUnits) {
  // given a camera that names none of its flaws, and one that sets them all
  const Scenario s = ParseScenario(R"(<scenario>
    <uav>
      <camera name="forward"/>
      <camera name="side" k1="-0.2" k2="0.05" k3="0.001" p1="0.001" p2="-0.001"
              read_noise_std="3" electrons_per_level="20" motion_blur="false" blur_depth_m="5"
              reference_exposure_ms="2" auto_exposure="false" exposure_ms="8"
              exposure_min_ms="0.1" exposure_max_ms="10" exposure_target="90"
              exposure_time_constant_s="0.5" gain_max="4" latency_ms="60" drop_probability="0.1"/>
    </uav>
  </scenario>)",
                                   "test.xml");
  const CameraSpec& plain = s.uavs[0].cameras[0];
  EXPECT_DOUBLE_EQ(plain.distortion.k1, -0.12);
  EXPECT_GT(plain.read_noise_std, 0.0);
  EXPECT_TRUE(plain.motion_blur && plain.auto_exposure);
  EXPECT_DOUBLE_EQ(plain.latency_s, 0.04);
  EXPECT_DOUBLE_EQ(plain.drop_probability, 0.02);
  const CameraSpec& c = s.uavs[0].cameras[1];
  EXPECT_DOUBLE_EQ(c.distortion.k2, 0.05);
  EXPECT_DOUBLE_EQ(c.distortion.p2, -0.001);
  EXPECT_DOUBLE_EQ(c.electrons_per_level, 20.0);
  EXPECT_FALSE(c.motion_blur);
  EXPECT_DOUBLE_EQ(c.reference_exposure_s, 0.002);
  EXPECT_DOUBLE_EQ(c.exposure_s, 0.008);
  EXPECT_DOUBLE_EQ(c.exposure_max_s, 0.010);
  EXPECT_DOUBLE_EQ(c.exposure_time_constant_s, 0.5);
  EXPECT_DOUBLE_EQ(c.latency_s, 0.06);
}

TEST(ScenarioLoader, LensThatFoldsOverOrExposureLongerThanAFrameIsRefused) {
  EXPECT_NE(ErrorOf(R"(<scenario><uav><camera k1="-0.6"/></uav></scenario>)").find("folds over"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"(<scenario><uav><camera rate_hz="100" exposure_max_ms="20"/></uav>
                       </scenario>)")
                .find("exposure_max_ms"),
            std::string::npos);
}

TEST(ScenarioLoader, LightingAndDistractorShapes) {
  const Scenario s = ParseScenario(R"(<scenario>
    <lighting sun_azimuth_deg="90" sun_elevation_deg="30" sun_intensity="0.8" ambient="0.2"
              sky_zenith="#102030" sky_horizon="white"/>
    <distractor shape="cylinder" x_m="10" y_m="5" size_m="0.6" height_m="0.9" colour="green"/>
    <distractor shape="panel" x_m="20" y_m="5" size_m="1.5" height_m="1" yaw_deg="90"/>
    <uav/>
  </scenario>)",
                                   "test.xml");
  EXPECT_NEAR(s.lighting.ToSun_W().y(), std::cos(30.0 * M_PI / 180.0), 1e-12);
  EXPECT_NEAR(s.lighting.ToSun_W().z(), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(s.lighting.ambient, 0.2);
  EXPECT_EQ(s.lighting.sky_zenith, (Colour{16, 32, 48}));
  ASSERT_EQ(s.distractors.size(), 2u);
  EXPECT_EQ(s.distractors[0].shape, DistractorSpec::Shape::kCylinder);
  EXPECT_DOUBLE_EQ(s.distractors[0].p_W.z(), 0.45);  // standing on the ground
  EXPECT_EQ(s.distractors[1].shape, DistractorSpec::Shape::kPanel);
  EXPECT_NEAR(s.distractors[1].yaw_rad, M_PI / 2, 1e-12);
  EXPECT_NE(ErrorOf(R"(<scenario><uav/><distractor shape="sphere" height_m="2"/></scenario>)")
                .find("no height_m"),
            std::string::npos);
}

}  // namespace
}  // namespace talon::sim
