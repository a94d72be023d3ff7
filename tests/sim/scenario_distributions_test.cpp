// Scenario attributes given as distributions ("A..B", "normal(M, S)") are drawn from the seed.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim/scenario_error.hpp"
#include "sim/scenario_loader.hpp"

namespace talon::sim {
namespace {

std::string ErrorOf(const std::string& xml) {
  try {
    ParseScenario(xml, "test.xml", 1);
  } catch (const ScenarioError& error) {
    return error.what();
  }
  return "";
}

Scenario WithWind(const std::string& wind_attributes, std::uint64_t seed) {
  return ParseScenario("<scenario><wind " + wind_attributes + "/><uav/></scenario>", "test.xml",
                       seed);
}

TEST(ScenarioDistributions, UniformDrawsCoverTheRangeWithTheUniformMeanAndVariance) {
  // Given a wind speed "1..5" (uniform: mean 3, variance (5 - 1)^2 / 12 = 4/3),
  // when loaded for 2000 seeds, then every draw is in range and the sample moments match.
  const int seeds = 2000;
  double sum = 0.0;
  double sum2 = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const double v = WithWind(R"(speed_m_s="1..5")", seed).wind.mean_speed_m_s;
    ASSERT_GE(v, 1.0);
    ASSERT_LE(v, 5.0);
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / seeds;
  const double variance = sum2 / seeds - mean * mean;
  // Standard error of the mean: sqrt(4/3 / 2000) = 0.026; 4 of them.
  EXPECT_NEAR(mean, 3.0, 0.11);
  EXPECT_NEAR(variance, 4.0 / 3.0, 0.12);
}

TEST(ScenarioDistributions, NormalDrawsHaveTheirMeanAndStdAndStayInTheAttributesRange) {
  // normal(3, 0.5) lies well inside the wind speed's range [0, 40]: untruncated moments.
  const int seeds = 2000;
  double sum = 0.0;
  double sum2 = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const double v = WithWind(R"x(speed_m_s="normal(3, 0.5)")x", seed).wind.mean_speed_m_s;
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / seeds;
  EXPECT_NEAR(mean, 3.0, 0.05);
  EXPECT_NEAR(std::sqrt(sum2 / seeds - mean * mean), 0.5, 0.04);
  // normal(0.2, 1) is truncated at the range's floor of 0: no draw below it.
  for (int seed = 1; seed <= 200; ++seed) {
    EXPECT_GE(WithWind(R"x(speed_m_s="normal(0.2, 1)")x", seed).wind.mean_speed_m_s, 0.0);
  }
}

TEST(ScenarioDistributions, TheSameSeedDrawsTheSameAndOtherSeedsDiffer) {
  const std::string wind = R"(speed_m_s="0..6" direction_deg="0..360")";
  const Scenario a = WithWind(wind, 7);
  const Scenario b = WithWind(wind, 7);
  const Scenario c = WithWind(wind, 8);
  EXPECT_EQ(a.wind.mean_speed_m_s, b.wind.mean_speed_m_s);
  EXPECT_EQ(a.wind.direction_rad, b.wind.direction_rad);
  EXPECT_NE(a.wind.mean_speed_m_s, c.wind.mean_speed_m_s);
  // Both draws are recorded, in file order, with what the file said.
  ASSERT_EQ(a.drawn.size(), 2u);
  EXPECT_EQ(a.drawn[0].element, "wind");
  EXPECT_EQ(a.drawn[0].attribute, "speed_m_s");
  EXPECT_EQ(a.drawn[0].given, "0..6");
  EXPECT_DOUBLE_EQ(a.drawn[0].value, a.wind.mean_speed_m_s);
  EXPECT_EQ(a.drawn[1].attribute, "direction_deg");
}

TEST(ScenarioDistributions, ADrawLeavesTheBalloonPlacementAsItWas) {
  // Distributions draw from their own stream: the same seed places the same balloons.
  const std::string balloons = R"(<balloons count="3" min_separation_m="5"/>)";
  const Scenario fixed = ParseScenario(
      "<scenario><wind speed_m_s=\"3\"/>" + balloons + "<uav/></scenario>", "test.xml", 11);
  const Scenario drawn = ParseScenario(
      "<scenario><wind speed_m_s=\"1..5\"/>" + balloons + "<uav/></scenario>", "test.xml", 11);
  ASSERT_EQ(fixed.balloons.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(fixed.balloons[k].p_W_base, drawn.balloons[k].p_W_base);
    EXPECT_EQ(fixed.balloons[k].height_m, drawn.balloons[k].height_m);
  }
}

TEST(ScenarioDistributions, BadDistributionsAreErrorsWithTheLine) {
  struct Case {
    const char* attributes;
    const char* message;
  };
  const std::vector<Case> cases = {
      {R"(speed_m_s="5..1")", "is an empty range"},
      {R"(speed_m_s="1..50")", "is out of range; expected 0 to 40"},
      {R"(speed_m_s="a..2")", "is not a number"},
      {R"x(speed_m_s="normal(3 1)")x", "expected \"normal(M, S)\""},
      {R"x(speed_m_s="normal(3, -1)")x", "is out of range"},
      {R"x(speed_m_s="normal(3, 1")x", "expected \"normal(M, S)\""},
  };
  for (const Case& c : cases) {
    const std::string error =
        ErrorOf(std::string("<scenario>\n<wind ") + c.attributes + "/></scenario>");
    EXPECT_NE(error.find("test.xml:2"), std::string::npos) << c.attributes << ": " << error;
    EXPECT_NE(error.find(c.message), std::string::npos) << c.attributes << ": " << error;
  }
  // A whole number (a count) and the seed never take a distribution.
  EXPECT_NE(ErrorOf(R"(<scenario><balloons count="1..3"/></scenario>)").find("not a distribution"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"(<scenario seed="1..3"/>)").find("cannot be a distribution"),
            std::string::npos);
}

}  // namespace
}  // namespace talon::sim
