#include "sim/state_estimator.hpp"

#include <algorithm>
#include <cmath>

#include "sim/check.hpp"

namespace talon::sim {
namespace {

// Sample times k / rate and step times n * step agree to rounding only.
constexpr double kTimeTolerance_s = 1e-9;

EstimatedState Interpolate(const EstimatedState& a, const EstimatedState& b, double time_s) {
  const double s = (time_s - a.time_s) / (b.time_s - a.time_s);
  EstimatedState out;
  out.time_s = time_s;
  out.p_WB = a.p_WB + s * (b.p_WB - a.p_WB);
  out.v_WB = a.v_WB + s * (b.v_WB - a.v_WB);
  out.q_WB = a.q_WB.slerp(s, b.q_WB);
  out.w_WB_B = a.w_WB_B + s * (b.w_WB_B - a.w_WB_B);
  return out;
}

}  // namespace

double EstimatedState::Yaw_rad() const {
  const Eigen::Vector3d x_B_W = q_WB * Eigen::Vector3d::UnitX();
  return std::atan2(x_B_W.y(), x_B_W.x());
}

StateEstimator::StateEstimator(const EstimatorParams& params, std::mt19937_64 gnss_noise,
                               std::mt19937_64 imu_noise)
    : params_(params),
      gnss_(params.gnss, std::move(gnss_noise)),
      imu_(params.imu, std::move(imu_noise)),
      filter_(params.filter, params.gnss) {
  TALON_SIM_CHECK(params.rate_hz > 0.0 && params.latency_s >= 0.0);
  gnss_.SetNoiseScale(params.gnss_noise_scale);
}

void StateEstimator::Update(const MultirotorState& truth, double time_s) {
  const ImuSample sample = imu_.Measure(truth, time_s);
  const bool fix_due =
      static_cast<double>(next_fix_) / params_.gnss.rate_hz <= time_s + kTimeTolerance_s;
  if (!filter_.initialised()) {
    TALON_SIM_CHECK(fix_due);
    ++next_fix_;
    filter_.Initialise(sample, gnss_.Measure(truth, time_s));
    published_ = filter_.estimate();
  } else {
    filter_.Predict(sample);
    if (fix_due) {
      ++next_fix_;
      filter_.Correct(gnss_.Measure(truth, time_s));
    }
  }
  history_.push_back(filter_.estimate());
  while (history_.front().time_s < time_s - kHistory_s - params_.latency_s) {
    history_.pop_front();
  }
  // Estimate k describes k / rate and arrives latency_s later; the newest arrived wins.
  while (true) {
    const double describes_s = static_cast<double>(next_publish_) / params_.rate_hz;
    if (describes_s + params_.latency_s > time_s + kTimeTolerance_s) break;
    published_ = EstimateAt(describes_s);
    ++next_publish_;
  }
}

EstimatedState StateEstimator::EstimateAt(double time_s) const {
  TALON_SIM_CHECK(!history_.empty());
  if (time_s <= history_.front().time_s) return history_.front();
  if (time_s >= history_.back().time_s) return history_.back();
  const auto after =
      std::lower_bound(history_.begin(), history_.end(), time_s,
                       [](const EstimatedState& e, double t) { return e.time_s < t; });
  if (std::abs(after->time_s - time_s) < kTimeTolerance_s) return *after;
  return Interpolate(*(after - 1), *after, time_s);
}

}  // namespace talon::sim
