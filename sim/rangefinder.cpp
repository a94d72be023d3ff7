#include "sim/rangefinder.hpp"

#include "sim/check.hpp"

namespace talon::sim {

Rangefinder::Rangefinder(const RangefinderParams& params, std::mt19937_64 noise)
    : params_(params), noise_(std::move(noise)) {
  TALON_SIM_CHECK(params.rate_hz > 0.0 && params.noise_std_m >= 0.0 && params.min_range_m >= 0.0 &&
                  params.max_range_m > params.min_range_m);
}

std::optional<double> Rangefinder::Measure(const MultirotorState& truth) {
  // The beam's direction's downward component: cos(tilt) for a beam along body -z.
  const double down = (truth.q_WB * Eigen::Vector3d::UnitZ()).z();
  const double noise_m = params_.noise_std_m * unit_normal_(noise_);
  if (down <= 1e-3 || truth.p_WB.z() <= 0.0) return std::nullopt;
  const double range_m = truth.p_WB.z() / down + noise_m;
  if (range_m < params_.min_range_m || range_m > params_.max_range_m) return std::nullopt;
  return range_m;
}

}  // namespace talon::sim
