#include "nodes/mission/tilt_wind_estimate.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace talon::nodes {
namespace {

constexpr double kGravity_m_s2 = 9.81;

}  // namespace

TiltWindEstimate::TiltWindEstimate(const Params& params) : params_(params) {
  const double k_variance =
      params_.tilt_per_airspeed_std_rad_per_m_s * params_.tilt_per_airspeed_std_rad_per_m_s;
  const double b_variance = params_.wind_tilt_std_rad * params_.wind_tilt_std_rad;
  prior_information_ =
      Eigen::Vector3d(1.0 / k_variance, 1.0 / b_variance, 1.0 / b_variance).asDiagonal();
  prior_information_mean_ =
      prior_information_ * Eigen::Vector3d(params_.tilt_per_airspeed_rad_per_m_s, 0.0, 0.0);
  Solve();
}

void TiltWindEstimate::Update(const PoseEstimate& pose) {
  if (!window_.empty() && !(pose.time_s > window_.back().time_s)) return;
  const Eigen::Vector3d thrust_axis_W = pose.q_WB.normalized() * Eigen::Vector3d::UnitZ();
  if (!start_height_m_) start_height_m_ = pose.p_WB.z();
  const double height_m = pose.p_WB.z() - *start_height_m_;
  if (height_m >= params_.min_height_m) has_flown_ = true;
  if (!has_flown_ && height_m < params_.max_standing_rise_m &&
      pose.v_WB.norm() < params_.max_standing_speed_m_s) {
    // Standing on the ground before take-off the vehicle is level: what the estimate says
    // is its error.
    ++level_samples_;
    level_error_W_ += (thrust_axis_W.head<2>() - level_error_W_) / level_samples_;
    if (level_samples_ == params_.min_level_samples) Solve();  // the direction's spread shrinks
  }
  window_.push_back({pose.time_s, pose.v_WB, thrust_axis_W.head<2>() - level_error_W_, height_m});
  while (window_.size() > 2 &&
         window_.back().time_s - window_[1].time_s >= params_.acceleration_window_s)
    window_.pop_front();
  const double span_s = window_.back().time_s - window_.front().time_s;
  if (span_s < params_.acceleration_window_s) return;
  // The window's mean acceleration is exactly (v_last - v_first) / span; the tilt and the
  // velocity it goes with are the window's means too, so the model holds term by term.
  Sample mean{window_.back().time_s, Eigen::Vector3d::Zero(), Eigen::Vector2d::Zero(),
              window_.front().height_m};
  for (const Sample& sample : window_) {
    mean.v_WB += sample.v_WB;
    mean.tilt_W += sample.tilt_W;
    mean.height_m = std::min(mean.height_m, sample.height_m);
  }
  mean.v_WB /= static_cast<double>(window_.size());
  mean.tilt_W /= static_cast<double>(window_.size());
  const Eigen::Vector3d a_W = (window_.back().v_WB - window_.front().v_WB) / span_s;
  const double dt_s = std::min(mean.time_s - last_taken_s_, params_.acceleration_window_s);
  last_taken_s_ = mean.time_s;
  TakeIn(mean, a_W, dt_s);
}

void TiltWindEstimate::TakeIn(const Sample& sample, const Eigen::Vector3d& a_W, double dt_s) {
  if (sample.height_m < params_.min_height_m) return;
  if (a_W.head<2>().norm() > params_.max_acceleration_m_s2) return;
  const double forget = std::exp(-dt_s / params_.memory_s);
  data_information_ *= forget;
  data_information_mean_ *= forget;
  // The tilt the drag alone asks for: thrust also carries the vertical and horizontal
  // acceleration.
  const Eigen::Vector2d drag_tilt =
      sample.tilt_W * (kGravity_m_s2 + a_W.z()) / kGravity_m_s2 - a_W.head<2>() / kGravity_m_s2;
  Eigen::Matrix<double, 2, 3> H;
  H << sample.v_WB.x(), -1.0, 0.0, sample.v_WB.y(), 0.0, -1.0;
  const double weight =
      dt_s / (params_.residual_std_rad * params_.residual_std_rad * params_.residual_correlation_s);
  data_information_ += weight * H.transpose() * H;
  data_information_mean_ += weight * H.transpose() * drag_tilt;
  observed_s_ += dt_s;
  Solve();
}

void TiltWindEstimate::Solve() {
  const Eigen::Matrix3d information = prior_information_ + data_information_;
  const Eigen::LDLT<Eigen::Matrix3d> factor = information.ldlt();
  const Eigen::Matrix3d covariance = factor.solve(Eigen::Matrix3d::Identity());
  theta_ = factor.solve(prior_information_mean_ + data_information_mean_);
  downwind_W_.reset();
  const Eigen::Vector2d b = theta_.tail<2>();
  const double b_norm = b.norm();
  if (b_norm < params_.min_wind_tilt_rad) return;
  // k > 0, so the wind blows along b; its direction is as uncertain as b across itself.
  const Eigen::Vector2d across = Eigen::Vector2d(-b.y(), b.x()) / b_norm;
  // The estimate's own lean error adds to b and no flight separates them: only standing
  // level measures it.
  const double lean_error_std_rad = level_samples_ >= params_.min_level_samples
                                        ? params_.calibrated_lean_error_std_rad
                                        : params_.lean_error_std_rad;
  const double across_std = std::sqrt(across.dot(covariance.bottomRightCorner<2, 2>() * across) +
                                      lean_error_std_rad * lean_error_std_rad);
  if (across_std / b_norm <= params_.max_direction_std_rad) downwind_W_ = b / b_norm;
}

Eigen::Vector2d TiltWindEstimate::wind_W_m_s() const {
  return theta_.tail<2>() / std::max(theta_.x(), 1e-4);
}

}  // namespace talon::nodes
