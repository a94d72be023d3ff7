#include "nodes/mission/tilt_wind_estimate.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <vector>

namespace talon::nodes {
namespace {

constexpr double kGravity_m_s2 = 9.81;
/// Gauss-Newton from the last solution: a bin changes it little, so a few steps converge.
constexpr int kMaxIterations = 8;
/// A step's change of the wind is capped: far from the solution (the first bins, a hover
/// where the curve is shallowest) an uncapped step overshoots and oscillates.
constexpr double kMaxWindStep_m_s = 2.0;
constexpr double kConvergedStep = 1e-4;
/// The drag scale stays positive: a drag that pushes against the airspeed is no airframe.
constexpr double kMinDragScale = 0.1;
/// A window whose headings average to less than this is a turn on the spot (the mean of
/// unit vectors shrinks as they spread), not steady flight.
constexpr double kMinHeadingSpread = 0.9;

/// The prior's (s, w_x, w_y): the airframe's drag as assumed, no wind.
Eigen::Vector3d PriorMean() {
  return Eigen::Vector3d(1.0, 0.0, 0.0);
}

}  // namespace

TiltWindEstimate::TiltWindEstimate(const Params& params) : params_(params) {
  const double wind_variance = params_.wind_std_m_s * params_.wind_std_m_s;
  prior_information_ = Eigen::Vector3d(1.0 / (params_.drag_scale_std * params_.drag_scale_std),
                                       1.0 / wind_variance, 1.0 / wind_variance)
                           .asDiagonal();
  theta_ = PriorMean();
}

TiltWindEstimate::Curve TiltWindEstimate::CurveAt(const Eigen::Vector2d& u_W,
                                                  const Eigen::Vector2d& heading_W) const {
  const double c1 = params_.linear_tilt_per_airspeed_rad_per_m_s;
  const double c2 = params_.quadratic_tilt_per_airspeed2_rad_per_m2_s2;
  const Eigen::Vector2d across_W(-heading_W.y(), heading_W.x());
  Curve curve;
  for (const Eigen::Vector2d& axis_W : {heading_W, across_W}) {
    const double u_m_s = axis_W.dot(u_W);
    curve.tilt_W += (c1 + c2 * std::abs(u_m_s)) * u_m_s * axis_W;
    curve.slope += (c1 + 2.0 * c2 * std::abs(u_m_s)) * axis_W * axis_W.transpose();
  }
  return curve;
}

Eigen::Vector2d TiltWindEstimate::DragTilt(const Eigen::Vector2d& u_W,
                                           const Eigen::Vector2d& heading_W, double s) const {
  return s * CurveAt(u_W, heading_W).tilt_W;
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
  }
  const Eigen::Vector2d body_x_W = (pose.q_WB.normalized() * Eigen::Vector3d::UnitX()).head<2>();
  const Eigen::Vector2d heading_W =
      body_x_W.norm() > 1e-6 ? Eigen::Vector2d(body_x_W.normalized()) : Eigen::Vector2d::UnitX();
  window_.push_back(
      {pose.time_s, pose.v_WB, thrust_axis_W.head<2>() - level_error_W_, height_m, heading_W});
  while (window_.size() > 2 &&
         window_.back().time_s - window_[1].time_s >= params_.acceleration_window_s)
    window_.pop_front();
  const double span_s = window_.back().time_s - window_.front().time_s;
  if (span_s < params_.acceleration_window_s) return;
  // The window's mean acceleration is exactly (v_last - v_first) / span; the tilt and the
  // velocity it goes with are the window's means too.
  Sample mean{window_.back().time_s, Eigen::Vector3d::Zero(), Eigen::Vector2d::Zero(),
              window_.front().height_m, Eigen::Vector2d::Zero()};
  for (const Sample& sample : window_) {
    mean.v_WB += sample.v_WB;
    mean.tilt_W += sample.tilt_W;
    mean.height_m = std::min(mean.height_m, sample.height_m);
    mean.heading_W += sample.heading_W;
  }
  mean.v_WB /= static_cast<double>(window_.size());
  mean.tilt_W /= static_cast<double>(window_.size());
  // Turning on the spot averages the heading toward nothing: such a window is no steady
  // flight.
  mean.heading_W /= static_cast<double>(window_.size());
  const Eigen::Vector3d a_W = (window_.back().v_WB - window_.front().v_WB) / span_s;
  const double dt_s = std::min(mean.time_s - last_taken_s_, params_.acceleration_window_s);
  last_taken_s_ = mean.time_s;
  TakeIn(mean, a_W, dt_s);
}

void TiltWindEstimate::TakeIn(const Sample& sample, const Eigen::Vector3d& a_W, double dt_s) {
  if (sample.height_m < params_.min_height_m ||
      a_W.head<2>().norm() > params_.max_acceleration_m_s2 ||
      sample.heading_W.norm() < kMinHeadingSpread || !sample.v_WB.allFinite() ||
      !sample.tilt_W.allFinite() || !a_W.allFinite()) {
    CloseBin();
    return;
  }
  // The tilt the drag alone asks for: thrust also carries the vertical and horizontal
  // acceleration.
  const Eigen::Vector2d drag_tilt_W =
      sample.tilt_W * (kGravity_m_s2 + a_W.z()) / kGravity_m_s2 - a_W.head<2>() / kGravity_m_s2;
  const double weight =
      dt_s / (params_.residual_std_rad * params_.residual_std_rad * params_.residual_correlation_s);
  if (open_bin_.weight <= 0.0) open_bin_.start_s = sample.time_s;
  open_bin_.time_s = sample.time_s;
  const double total = open_bin_.weight + weight;
  open_bin_.v_W += (weight / total) * (sample.v_WB.head<2>() - open_bin_.v_W);
  open_bin_.drag_tilt_W += (weight / total) * (drag_tilt_W - open_bin_.drag_tilt_W);
  open_bin_.heading_W += (weight / total) * (sample.heading_W - open_bin_.heading_W);
  open_bin_.weight = total;
  observed_s_ += dt_s;
  if (sample.time_s - open_bin_.start_s >= params_.bin_s) CloseBin();
}

void TiltWindEstimate::CloseBin() {
  if (!(open_bin_.weight > 0.0)) return;
  open_bin_.heading_W.normalize();
  bins_.push_back(open_bin_);
  open_bin_ = Bin{};
  while (!bins_.empty() &&
         bins_.back().time_s - bins_.front().time_s > params_.kept_memories * params_.memory_s)
    bins_.pop_front();
  Solve();
}

void TiltWindEstimate::Solve() {
  if (bins_.empty()) return;
  const double now_s = bins_.back().time_s;
  // Each bin's weight, forgotten by its age: the same for every iteration.
  std::vector<double> weights;
  weights.reserve(bins_.size());
  for (const Bin& bin : bins_)
    weights.push_back(bin.weight * std::exp(-(now_s - bin.time_s) / params_.memory_s));
  Eigen::Matrix3d information = prior_information_;
  // How the solution moves with a tilt offset common to every bin: the lean error's reach.
  Eigen::Matrix<double, 3, 2> offset_information = Eigen::Matrix<double, 3, 2>::Zero();
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    information = prior_information_;
    offset_information.setZero();
    Eigen::Vector3d gradient = prior_information_ * (PriorMean() - theta_);
    const double s = theta_.x();
    const Eigen::Vector2d w_W = theta_.tail<2>();
    for (std::size_t i = 0; i < bins_.size(); ++i) {
      const Bin& bin = bins_[i];
      const double weight = weights[i];
      const Curve curve = CurveAt(bin.v_W - w_W, bin.heading_W);
      Eigen::Matrix<double, 2, 3> jacobian;
      jacobian.col(0) = curve.tilt_W;
      jacobian.rightCols<2>() = -s * curve.slope;
      const Eigen::Vector2d residual_W = bin.drag_tilt_W - s * curve.tilt_W;
      information += weight * jacobian.transpose() * jacobian;
      offset_information += weight * jacobian.transpose();
      gradient += weight * jacobian.transpose() * residual_W;
    }
    Eigen::Vector3d step = information.ldlt().solve(gradient);
    const double wind_step_m_s = step.tail<2>().norm();
    if (wind_step_m_s > kMaxWindStep_m_s) step *= kMaxWindStep_m_s / wind_step_m_s;
    const Eigen::Vector3d before = theta_;
    theta_ += step;
    theta_.x() = std::max(theta_.x(), kMinDragScale);
    if (!theta_.allFinite()) {
      theta_ = PriorMean();
      break;
    }
    if ((theta_ - before).norm() < kConvergedStep) break;
  }
  downwind_W_.reset();
  const Eigen::Vector2d w_W = theta_.tail<2>();
  const double w_m_s = w_W.norm();
  if (w_m_s < params_.min_wind_m_s) return;
  const Eigen::LDLT<Eigen::Matrix3d> factor = information.ldlt();
  const Eigen::Matrix3d covariance = factor.solve(Eigen::Matrix3d::Identity());
  // The estimate's own lean error, a tilt offset no flight separates from the wind (only
  // standing level measures it), moves the wind by the offset's reach times it.
  const double lean_error_std_rad = level_samples_ >= params_.min_level_samples
                                        ? params_.calibrated_lean_error_std_rad
                                        : params_.lean_error_std_rad;
  const Eigen::Matrix<double, 2, 2> reach = factor.solve(offset_information).bottomRows<2>();
  const Eigen::Matrix2d wind_covariance =
      covariance.bottomRightCorner<2, 2>() +
      lean_error_std_rad * lean_error_std_rad * reach * reach.transpose();
  const Eigen::Vector2d across = Eigen::Vector2d(-w_W.y(), w_W.x()) / w_m_s;
  const double across_std_m_s = std::sqrt(across.dot(wind_covariance * across));
  if (across_std_m_s / w_m_s <= params_.max_direction_std_rad) downwind_W_ = w_W / w_m_s;
}

}  // namespace talon::nodes
