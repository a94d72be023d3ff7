#pragma once

#include <Eigen/Core>
#include <array>

namespace talon::perception {

/// Noise parameters of BoxKalmanFilter, in pixels and seconds.
struct BoxKalmanParams {
  /// White-noise acceleration of the box centre and of its size.
  double centre_accel_std_px_s2 = 400.0;
  double size_accel_std_px_s2 = 100.0;
  /// Measurement noise of a detected box's centre and size.
  double centre_measurement_std_px = 1.5;
  double size_measurement_std_px = 2.0;
  /// Initial uncertainty of the rates (the first detection gives no rate).
  double initial_rate_std_px_s = 150.0;

  /// Throws std::invalid_argument unless every value is positive and finite.
  void Validate() const;
};

/// Constant-velocity Kalman filter on a box: state [cx, cy, w, h, vcx, vcy, vw, vh] in
/// pixels and pixels per second, measurement [cx, cy, w, h].
///
/// With the noise above diagonal per component, the four (value, rate) pairs never
/// correlate, so the 8x8 covariance stays block-diagonal in 2x2 blocks: the filter keeps
/// those four blocks and is exact, at a fraction of the cost of dense 8x8 algebra.
class BoxKalmanFilter {
 public:
  using State = Eigen::Matrix<double, 8, 1>;
  using Covariance = Eigen::Matrix<double, 8, 8>;

  /// Starts at the measured box with zero rates.
  BoxKalmanFilter(const Eigen::Vector4d& box_cxcywh_px, const BoxKalmanParams& params);

  /// x <- F x, P <- F P F' + Q over dt_s. Throws std::invalid_argument unless dt_s >= 0.
  void Predict(double dt_s);

  /// Standard Kalman correction with a measured [cx, cy, w, h].
  void Update(const Eigen::Vector4d& box_cxcywh_px);

  /// [cx, cy, w, h], with the size floored at one pixel.
  Eigen::Vector4d box_cxcywh_px() const;
  Eigen::Vector2d centre_px() const { return {value_[0], value_[1]}; }
  /// Variance of the predicted centre, summed over x and y.
  double centre_variance_px2() const { return cov_[0].p_vv + cov_[1].p_vv; }
  State state() const;
  Covariance covariance() const;

 private:
  // Per component i: value_[i], rate_[i], covariance [[p_vv, p_vr], [p_vr, p_rr]].
  struct Block {
    double p_vv = 0, p_vr = 0, p_rr = 0;
  };
  std::array<double, 4> value_{};
  std::array<double, 4> rate_{};
  std::array<Block, 4> cov_{};
  std::array<double, 4> accel_var_{};
  std::array<double, 4> measurement_var_{};
};

}  // namespace talon::perception
