#pragma once

#include <Eigen/Core>
#include <deque>
#include <optional>

#include "nodes/platform/platform.hpp"

namespace talon::nodes {

/// The wind, from how the vehicle leans. A multirotor in steady flight tilts its thrust
/// until the horizontal part balances the drag of its airspeed, v - w; accelerating tilts it
/// too. Linear in the airspeed, the horizontal part t of the unit thrust axis obeys
///   t (g + a_z) / g - a_h / g = k (v - w)  =  k v - b,   b = k w,
/// with k the tilt per m/s of airspeed (drag slope over weight). Holding still measures b
/// directly; cruising along one line measures b across the line and k v - b along it, so the
/// prior on k fills in until a second heading separates them. Estimated by least squares
/// over (k, b): a Gaussian prior, then every steady airborne pose, older ones forgotten.
/// The mission uses the direction (approach from downwind, where a pole freed of its balloon
/// springs away from the vehicle; which side of a popped balloon its pole stands).
class TiltWindEstimate {
 public:
  struct Params {
    /// Prior on k and its spread: an M600-class hexacopter, 0.75 N per m/s of airspeed at
    /// 3 m/s over 93 N of weight; a lane flown both ways measures it.
    double tilt_per_airspeed_rad_per_m_s = 0.008;
    double tilt_per_airspeed_std_rad_per_m_s = 0.004;
    /// Prior spread of b (0.05 rad is about 6 m/s of wind).
    double wind_tilt_std_rad = 0.05;
    /// Spread of one pose's residual (gusts, attitude noise) and how long it stays
    /// correlated: together, how much a second of flight tells.
    double residual_std_rad = 0.01;
    double residual_correlation_s = 2.0;
    /// Older poses count less, by exp(-age / memory_s): the wind drifts.
    double memory_s = 60.0;
    /// Poses are taken in as means over this window, the acceleration as the velocity's
    /// change across it.
    double acceleration_window_s = 1.0;
    /// Poses accelerating harder than this (turns, stops) are left out: the linear model
    /// is weakest there.
    double max_acceleration_m_s2 = 1.0;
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
    /// The direction is told only when b is at least this large (about 1 m/s of wind) and
    /// known to within max_direction_std_rad, the lean error counted.
    double min_wind_tilt_rad = 0.006;
    double max_direction_std_rad = 0.35;
  };

  TiltWindEstimate() : TiltWindEstimate(Params{}) {}
  explicit TiltWindEstimate(const Params& params);

  void Update(const PoseEstimate& pose);
  /// Unit vector the wind blows toward, in the world's horizontal plane; nullopt until the
  /// flight so far tells it.
  const std::optional<Eigen::Vector2d>& downwind_W() const { return downwind_W_; }
  /// Best estimate of the wind's horizontal velocity (b / k), told or not.
  Eigen::Vector2d wind_W_m_s() const;
  /// Best estimate of k.
  double tilt_per_airspeed_rad_per_m_s() const { return theta_.x(); }
  /// Steady airborne flight taken in so far.
  double observed_s() const { return observed_s_; }

 private:
  struct Sample {
    double time_s;
    Eigen::Vector3d v_WB;
    Eigen::Vector2d tilt_W;
    double height_m;  ///< Above the first pose (a window's lowest).
  };
  void TakeIn(const Sample& sample, const Eigen::Vector3d& a_W, double dt_s);
  /// (k, b_x, b_y) and the direction told, from the information so far: once per pose taken
  /// in, not at every question (leaves, the runtime and the trace ask several times a tick).
  void Solve();

  Params params_;
  Eigen::Matrix3d prior_information_;
  Eigen::Vector3d prior_information_mean_;
  Eigen::Matrix3d data_information_ = Eigen::Matrix3d::Zero();
  Eigen::Vector3d data_information_mean_ = Eigen::Vector3d::Zero();
  std::deque<Sample> window_;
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
