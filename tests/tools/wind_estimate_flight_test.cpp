// TiltWindEstimate on a simulated M600 in a known wind: what the mission estimates from the
// estimated attitude (lean error and all) against the wind the scenario blows: the direction
// and the speed the mission uses, within the spread the gusts and the attitude's error leave.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "nodes/mission/tilt_wind_estimate.hpp"
#include "sim/scenario_loader.hpp"
#include "tools/mission/sim_platform.hpp"

namespace talon::tools {
namespace {

constexpr double kDeg = M_PI / 180.0;

class WindFlight {
 public:
  WindFlight(double speed_m_s, double direction_deg, double gust_std_m_s) : scenario_(Load()) {
    scenario_.wind.mean_speed_m_s = speed_m_s;
    scenario_.wind.direction_rad = direction_deg * kDeg;
    scenario_.wind.gust_std_m_s = gust_std_m_s;
    scenario_.balloons.clear();  // nothing to fly into along the lanes
    world_.emplace(scenario_);
    platform_.emplace(*world_, 0);
  }

  /// Holds velocity v_W at 4 m for duration_s, feeding every pose to the estimate.
  void Fly(const Eigen::Vector2d& v_W, double duration_s) {
    const double end_s = world_->time_s() + duration_s;
    while (world_->time_s() < end_s) {
      const nodes::PoseEstimate pose = platform_->pose();
      wind_.Update(pose);
      control::VelocityCommand command;
      command.v_WB = Eigen::Vector3d(v_W.x(), v_W.y(), std::clamp(4.0 - pose.p_WB.z(), -1.0, 1.0));
      platform_->Send(command);
      world_->StepFor(0.02);
    }
  }

  double DirectionError_rad() const {
    const auto downwind = wind_.downwind_W();
    if (!downwind) return M_PI;
    const Eigen::Vector2d truth(std::cos(scenario_.wind.direction_rad),
                                std::sin(scenario_.wind.direction_rad));
    return std::acos(std::clamp(downwind->dot(truth), -1.0, 1.0));
  }
  const nodes::TiltWindEstimate& wind() const { return wind_; }
  const sim::MultirotorParams& airframe() const { return scenario_.uavs[0].multirotor; }

 private:
  static sim::Scenario Load() {
    return sim::LoadScenario(std::string(TALON_TOOLS_TEST_DATA) + "/run/one_balloon.xml");
  }
  sim::Scenario scenario_;
  std::optional<sim::World> world_;
  std::optional<SimPlatform> platform_;
  nodes::TiltWindEstimate wind_;
};

TEST(WindEstimateFlight, StandingThenClimbingTellsTheWindFromTheHoverTilt) {
  WindFlight flight(3.0, 60.0, 0.0);
  flight.Fly({0.0, 0.0}, 1.0);  // on the ground, motors idle: the lean error is measured
  flight.Fly({0.0, 0.0}, 12.0);
  // 10 deg held while the attitude's error was a constant lean the ground could measure; on
  // the navigation filter (tilt error = accelerometer bias / g, plus the complementary
  // filter's lag under changing thrust) hover alone tells the direction to about 18 deg.
  EXPECT_LT(flight.DirectionError_rad(), 25 * kDeg) << flight.DirectionError_rad() / kDeg;
}

TEST(WindEstimateFlight, OneLaneThenTheWayBackTellTheWindWithoutEverHovering) {
  // A search lane across the wind's line and back, as a team UAV flies without stopping;
  // take-off straight into the lane.
  WindFlight flight(3.0, 200.0, 0.5);
  flight.Fly({0.0, 0.0}, 1.0);
  flight.Fly({2.0, 0.0}, 25.0);
  EXPECT_LT(flight.DirectionError_rad(), 25 * kDeg) << "one lane: the prior's drag along it";
  flight.Fly({-2.0, 0.0}, 25.0);
  EXPECT_LT(flight.DirectionError_rad(), 15 * kDeg) << "both ways: the drag measured";
  // The airframe is the one the estimate's drag curve describes: the speed comes out too
  // (3.85 m/s here), within what the attitude estimate's error leaves: 0.005 rad of it reads
  // as about 0.8 m/s of wind across the lanes, whose airspeed across them is 1 m/s (the
  // drag's slope there is the rotors' and a little of the body's).
  EXPECT_NEAR(flight.wind().wind_W_m_s().norm(), 3.0, 1.0);
  EXPECT_NEAR(flight.wind().drag_scale(), 1.0, 0.2);
}

TEST(WindEstimateFlight, TheEstimatesDragCurveIsTheSimulatedAirframes) {
  // Along a body axis the simulator's drag is the curve the estimate assumes, over the
  // weight: rotor drag c u plus 0.5 rho Cd A u^2.
  const sim::MultirotorParams airframe = WindFlight(0.0, 0.0, 0.0).airframe();
  const nodes::TiltWindEstimate wind;
  for (const double u_m_s : {1.0, 3.0, 6.0}) {
    const double drag_N =
        airframe.rotor_drag_Ns_per_m * u_m_s +
        0.5 * 1.225 * airframe.drag_coefficient * airframe.drag_area_m2.x() * u_m_s * u_m_s;
    EXPECT_NEAR(wind.DragTilt(Eigen::Vector2d(u_m_s, 0.0), Eigen::Vector2d::UnitX(), 1.0).x(),
                drag_N / (airframe.mass_kg * 9.81), 0.01 * drag_N / (airframe.mass_kg * 9.81))
        << u_m_s;
  }
}

TEST(WindEstimateFlight, CalmAirTellsNoDirection) {
  WindFlight flight(0.0, 0.0, 0.0);
  flight.Fly({0.0, 0.0}, 1.0);
  flight.Fly({2.0, 0.0}, 20.0);
  flight.Fly({-2.0, 0.0}, 20.0);
  EXPECT_FALSE(flight.wind().downwind_W().has_value())
      << "told wind toward " << flight.wind().wind_W_m_s().transpose();
}

}  // namespace
}  // namespace talon::tools
