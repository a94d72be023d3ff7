#include "control/guidance/pixel_direction_guidance.hpp"

#include <algorithm>
#include <cmath>

#include "control/common/require.hpp"
#include "control/frames/attitude.hpp"

namespace talon::control {

PixelDirectionGuidance::PixelDirectionGuidance(const Params& params) : params_(params) {
  const Params& p = params_;
  TALON_CONTROL_REQUIRE(std::isfinite(p.focal_length_px) && p.focal_length_px > 0.0,
                        "focal_length_px must be positive, got " << p.focal_length_px);
  TALON_CONTROL_REQUIRE(p.principal_point_px.allFinite(), "principal_point_px must be finite");
  TALON_CONTROL_REQUIRE(std::isfinite(p.cruise_speed_m_s) && p.cruise_speed_m_s > 0.0,
                        "cruise_speed_m_s must be positive, got " << p.cruise_speed_m_s);
  TALON_CONTROL_REQUIRE(
      std::isfinite(p.terminal_speed_m_s) && p.terminal_speed_m_s > 0.0 &&
          p.terminal_speed_m_s <= p.cruise_speed_m_s,
      "terminal_speed_m_s must be in (0, cruise_speed_m_s], got " << p.terminal_speed_m_s);
  TALON_CONTROL_REQUIRE(std::isfinite(p.terminal_range_m) && p.terminal_range_m >= 0.0 &&
                            std::isfinite(p.slow_down_range_m) &&
                            p.slow_down_range_m >= p.terminal_range_m,
                        "need 0 <= terminal_range_m <= slow_down_range_m, got "
                            << p.terminal_range_m << " and " << p.slow_down_range_m);
  TALON_CONTROL_REQUIRE(p.p_BC.allFinite() && p.p_BS.allFinite(),
                        "camera and spike offsets p_BC, p_BS must be finite");
  TALON_CONTROL_REQUIRE(std::isfinite(p.lead_time_max_s) && p.lead_time_max_s >= 0.0,
                        "lead_time_max_s must be >= 0, got " << p.lead_time_max_s);
  p.yaw.Validate();
}

double PixelDirectionGuidance::ScheduledSpeed_m_s(std::optional<double> range_m) const {
  const Params& p = params_;
  if (!range_m) return p.cruise_speed_m_s;
  const double span_m = p.slow_down_range_m - p.terminal_range_m;
  if (span_m <= 0.0) {
    return *range_m > p.terminal_range_m ? p.cruise_speed_m_s : p.terminal_speed_m_s;
  }
  const double blend = std::clamp((*range_m - p.terminal_range_m) / span_m, 0.0, 1.0);
  return p.terminal_speed_m_s + blend * (p.cruise_speed_m_s - p.terminal_speed_m_s);
}

FrameVector<Camera> PixelDirectionGuidance::PixelRay_C(const Eigen::Vector2d& pixel_px) const {
  const Eigen::Vector2d centred_px = pixel_px - params_.principal_point_px;
  return FrameVector<Camera>(
      Eigen::Vector3d(centred_px.x(), centred_px.y(), params_.focal_length_px).normalized());
}

Eigen::Vector2d PixelDirectionGuidance::RotationalFlow_px_s(
    const Eigen::Vector2d& pixel_px, const FrameVector<Camera>& w_WC_C) const {
  const double f = params_.focal_length_px;
  const Eigen::Vector2d xy = (pixel_px - params_.principal_point_px) / f;
  const double x = xy.x();
  const double y = xy.y();
  const Eigen::Vector3d& w = w_WC_C.v;
  // A still point seen from a camera turning at w: dP_C/dt = -w x P_C, projected.
  return f * Eigen::Vector2d(x * y * w.x() - (1.0 + x * x) * w.y() + y * w.z(),
                             (1.0 + y * y) * w.x() - x * y * w.y() - x * w.z());
}

PixelDirectionGuidance::Output PixelDirectionGuidance::Compute(
    const UavState& state, const Rotation<Body, Camera>& R_BC,
    const Observation& observation) const {
  TALON_CONTROL_REQUIRE(
      observation.pixel_px.allFinite() && observation.pixel_velocity_px_s.allFinite(),
      "observation pixel and pixel velocity must be finite");
  TALON_CONTROL_REQUIRE(
      !observation.range_m || (std::isfinite(*observation.range_m) && *observation.range_m >= 0.0),
      "observation range must be finite and >= 0");
  TALON_CONTROL_REQUIRE(state.R_WB.matrix().allFinite() && R_BC.matrix().allFinite(),
                        "rotations must be finite");
  TALON_CONTROL_REQUIRE(state.w_WB_B.allFinite(), "angular velocity w_WB_B must be finite");

  Output out;
  out.speed_m_s = ScheduledSpeed_m_s(observation.range_m);

  // Time to go at the scheduled speed bounds the lead: leading by more than the time left
  // aims where the balloon will be after we have passed it.
  out.lead_time_s = params_.lead_time_max_s;
  if (observation.range_m) {
    out.lead_time_s = std::min(out.lead_time_s, *observation.range_m / out.speed_m_s);
  }
  const FrameVector<Camera> w_WC_C = R_BC.Inverse() * FrameVector<Body>(state.w_WB_B);
  out.target_pixel_velocity_px_s =
      observation.pixel_velocity_px_s - RotationalFlow_px_s(observation.pixel_px, w_WC_C);
  const Eigen::Vector2d led_px =
      observation.pixel_px + out.target_pixel_velocity_px_s * out.lead_time_s;
  out.o_C = PixelRay_C(led_px);

  FrameVector<Body> direction_B = R_BC * out.o_C;
  if (observation.range_m) {
    // Aim the spike tip: p_ST_B = p_BC_B + R_BC * (range * o_C) - p_BS_B.
    const FrameVector<Body> p_BT_B =
        FrameVector<Body>(params_.p_BC) + R_BC * (out.o_C * *observation.range_m);
    const Eigen::Vector3d p_ST_B = p_BT_B.v - params_.p_BS;
    // Inside the spike's reach the target is "behind" the tip; keep the camera ray there
    // rather than reversing.
    if (p_ST_B.norm() > 1e-6 && p_ST_B.dot(direction_B.v) > 0.0) {
      direction_B = FrameVector<Body>(p_ST_B.normalized());
      out.spike_compensated = true;
    }
  }
  const FrameVector<World> direction_W = state.R_WB * direction_B;
  out.command.v_WB = out.speed_m_s * direction_W.v;

  const double yaw_WB_rad = Attitude::YawOf(state.R_WB);
  const double horizontal = std::hypot(direction_W.v.x(), direction_W.v.y());
  // Straight up or down there is no heading to turn to; hold the current one.
  out.yaw_desired_rad =
      horizontal > 1e-6 ? std::atan2(direction_W.v.y(), direction_W.v.x()) : yaw_WB_rad;
  out.command.yaw_rate_rad_s = params_.yaw.Command(yaw_WB_rad, out.yaw_desired_rad);
  return out;
}

}  // namespace talon::control
