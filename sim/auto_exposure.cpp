#include "sim/auto_exposure.hpp"

#include <algorithm>
#include <cmath>

#include "sim/check.hpp"

namespace talon::sim {

AutoExposure::AutoExposure(const CameraSpec& spec)
    : enabled_(spec.auto_exposure),
      target_(spec.exposure_target),
      time_constant_s_(spec.exposure_time_constant_s),
      exposure_min_s_(spec.exposure_min_s),
      exposure_max_s_(spec.exposure_max_s),
      gain_max_(spec.gain_max),
      frame_period_s_(1.0 / spec.rate_hz),
      reference_exposure_s_(spec.reference_exposure_s),
      exposure_s_(spec.exposure_s) {
  TALON_SIM_CHECK(reference_exposure_s_ > 0.0 && exposure_s_ > 0.0 && spec.rate_hz > 0.0);
  TALON_SIM_CHECK(!enabled_ || (target_ > 0.0 && time_constant_s_ > 0.0 && exposure_min_s_ > 0.0 &&
                                exposure_max_s_ >= exposure_min_s_ && gain_max_ >= 1.0));
  if (enabled_) exposure_s_ = std::clamp(exposure_s_, exposure_min_s_, exposure_max_s_);
}

void AutoExposure::Update(double time_s, double mean_level) {
  const double dt_s = last_time_s_ ? time_s - *last_time_s_ : frame_period_s_;
  last_time_s_ = time_s;
  if (!enabled_ || !(dt_s > 0.0)) return;
  // A black frame (lens cap, night) says only "more": treat it as one level.
  const double ratio = target_ / std::max(mean_level, 1.0);
  const double alpha = 1.0 - std::exp(-dt_s / time_constant_s_);
  const double product = std::clamp(exposure_s_ * gain_ * std::pow(ratio, alpha), exposure_min_s_,
                                    exposure_max_s_ * gain_max_);
  exposure_s_ = std::clamp(product, exposure_min_s_, exposure_max_s_);
  gain_ = std::clamp(product / exposure_s_, 1.0, gain_max_);
}

}  // namespace talon::sim
