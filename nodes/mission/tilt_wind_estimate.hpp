#pragma once

#include <Eigen/Core>
#include <deque>
#include <optional>

#include "nodes/platform/platform.hpp"

namespace talon::nodes {

/// The wind, from how the vehicle leans. A multirotor in steady flight tilts its thrust
/// until the horizontal part balances the drag of its airspeed u = v - w; accelerating tilts
/// it too. With the airframe's drag curve over its weight, per body axis (the heading's and
/// the one across it) D_i(u) / (m g) = (c1 + c2 |u_i|) u_i (rotor drag linear in the airspeed,
/// body drag quadratic), the horizontal part t of the unit thrust axis obeys
///   t (g + a_z) / g - a_h / g = s D(v - w) / (m g),
/// with s the airframe's drag against the curve assumed (payload, wear). Estimated by
/// Gauss-Newton least squares over (s, w): a Gaussian prior, then every steady airborne
/// pose, older ones forgotten. The drag is not linear in the airspeed (2.4 times the tilt per
/// m/s at 5 m/s as at 1 m/s on an M600): a straight line through it reads a wind measured
/// hovering, where the curve is shallow, against a slope measured cruising into it, where it
/// is steep, and tells the wind slow (over 40 seeds of the default scenario, a median 0.87 of
/// its speed). Body drag is per axis, not of the airspeed's length: flying a lane at 2 m/s
/// into a 2.8 m/s wind with 1 m/s across it, the body drag across the lane is 0.43 of what
/// |u| u would make it.
/// The mission uses the direction (approach from downwind, where a pole freed of its balloon
/// springs away from the vehicle; which side of a popped balloon its pole stands) and the
/// speed (whether to fly through a balloon, how wide the approach cone).
class TiltWindEstimate {
 public:
  struct Params {
    /// The drag curve over the weight: an M600-class hexacopter, 9.5 kg, 0.3 N per m/s of
    /// rotor drag and 0.5 rho Cd A = 0.153 N per (m/s)^2 of body drag (0.9 N and 1.4 N at
    /// 3 m/s).
    double linear_tilt_per_airspeed_rad_per_m_s = 0.0032;
    double quadratic_tilt_per_airspeed2_rad_per_m2_s2 = 0.00164;
    /// Prior spread of s around 1.
    double drag_scale_std = 0.4;
    /// Prior spread of each component of the wind.
    double wind_std_m_s = 6.0;
    /// Spread of one pose's residual (gusts, attitude noise) and how long it stays
    /// correlated: together, how much a second of flight tells.
    double residual_std_rad = 0.01;
    double residual_correlation_s = 2.0;
    /// Older poses count less, by exp(-age / memory_s): the wind drifts.
    double memory_s = 60.0;
    /// Poses are taken in as means over this window, the acceleration as the velocity's
    /// change across it.
    double acceleration_window_s = 1.0;
    /// Poses accelerating harder than this (turns, stops) are left out: the model is
    /// weakest there.
    double max_acceleration_m_s2 = 1.0;
    /// Steady flight is kept as means over this long, and the estimate solved once per
    /// such bin.
    double bin_s = 0.5;
    /// Bins older than this many memory_s weigh nothing worth keeping.
    double kept_memories = 6.0;
    /// Heights are above the first pose, where the vehicle stood (the estimate's own height
    /// is off by decimetres). Poses lower than this are on or near the ground.
    double min_height_m = 0.7;
    /// The attitude estimate leans wrongly by about this much (IMU mounting, accelerometer
    /// bias) until standing level on the ground before take-off has measured it, then by
    /// about calibrated_lean_error_std_rad. Taken as fixed in the world frame, as the
    /// simulator's estimator has it (a body-fixed error would turn with the yaw).
    double lean_error_std_rad = 0.005;
    double calibrated_lean_error_std_rad = 0.001;
    /// Standing before the first take-off (a mission starts on level ground): risen less
    /// than this, and slower; so many poses measure the lean error.
    double max_standing_rise_m = 0.15;
    double max_standing_speed_m_s = 0.1;
    int min_level_samples = 10;
    /// The direction is told only for a wind of at least this speed, known to within
    /// max_direction_std_rad, the lean error counted.
    double min_wind_m_s = 0.75;
    double max_direction_std_rad = 0.35;
  };

  TiltWindEstimate() : TiltWindEstimate(Params{}) {}
  explicit TiltWindEstimate(const Params& params);

  void Update(const PoseEstimate& pose);
  /// Unit vector the wind blows toward, in the world's horizontal plane; nullopt until the
  /// flight so far tells it.
  const std::optional<Eigen::Vector2d>& downwind_W() const { return downwind_W_; }
  /// Best estimate of the wind's horizontal velocity, told or not.
  Eigen::Vector2d wind_W_m_s() const { return theta_.tail<2>(); }
  /// Best estimate of s, the airframe's drag against the curve in Params.
  double drag_scale() const { return theta_.x(); }
  /// Steady airborne flight taken in so far.
  double observed_s() const { return observed_s_; }
  /// The drag tilt the model asks for at airspeed u_W, the body's x axis heading along the
  /// unit vector heading_W, for drag scale s.
  Eigen::Vector2d DragTilt(const Eigen::Vector2d& u_W, const Eigen::Vector2d& heading_W,
                           double s) const;

 private:
  struct Sample {
    double time_s;
    Eigen::Vector3d v_WB;
    Eigen::Vector2d tilt_W;
    double height_m;            ///< Above the first pose (a window's lowest).
    Eigen::Vector2d heading_W;  ///< Where the body's x axis points, horizontally.
  };
  /// Steady flight over one bin: the weighted means of the velocity and the drag tilt.
  struct Bin {
    double start_s = 0.0;
    double time_s = 0.0;  ///< Of its last pose.
    double weight = 0.0;
    Eigen::Vector2d v_W = Eigen::Vector2d::Zero();
    Eigen::Vector2d drag_tilt_W = Eigen::Vector2d::Zero();
    Eigen::Vector2d heading_W = Eigen::Vector2d::Zero();
  };
  /// The drag curve over the weight at airspeed u_W, the body heading along heading_W: its
  /// tilt and its slope d tilt / d u (per body axis c1 + 2 c2 |u_i|).
  struct Curve {
    Eigen::Vector2d tilt_W = Eigen::Vector2d::Zero();
    Eigen::Matrix2d slope = Eigen::Matrix2d::Zero();
  };
  Curve CurveAt(const Eigen::Vector2d& u_W, const Eigen::Vector2d& heading_W) const;
  void TakeIn(const Sample& sample, const Eigen::Vector3d& a_W, double dt_s);
  /// Closes the open bin: a bin is steady flight without a break.
  void CloseBin();
  /// (s, w) and the direction told, from the bins so far: once per bin closed, not at every
  /// question (leaves, the runtime and the trace ask several times a tick).
  void Solve();

  Params params_;
  Eigen::Matrix3d prior_information_;
  std::deque<Sample> window_;
  std::deque<Bin> bins_;
  Bin open_bin_;
  std::optional<double> start_height_m_;
  Eigen::Vector2d level_error_W_ = Eigen::Vector2d::Zero();
  int level_samples_ = 0;
  bool has_flown_ = false;
  double last_taken_s_ = 0.0;
  double observed_s_ = 0.0;
  Eigen::Vector3d theta_ = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector2d> downwind_W_;
};

}  // namespace talon::nodes
