#pragma once

#include <cstdint>
#include <deque>
#include <random>

#include "sim/estimated_state.hpp"
#include "sim/estimator_params.hpp"
#include "sim/gnss_receiver.hpp"
#include "sim/imu.hpp"
#include "sim/multirotor_state.hpp"
#include "sim/navigation_filter.hpp"

namespace talon::sim {

/// A vehicle's navigation: its GNSS receiver and IMU measure the truth, its NavigationFilter
/// fuses them every physics step. The autopilot flies on flight_estimate() (on board, no
/// delay); the mission sees estimate(), published at params.rate_hz, each estimate arriving
/// params.latency_s after the instant it describes (its time_s). A short history answers
/// EstimateAt(t), for stamping a camera frame with the pose at its exposure.
class StateEstimator {
 public:
  StateEstimator(const EstimatorParams& params, std::mt19937_64 gnss_noise,
                 std::mt19937_64 imu_noise);

  /// Stage "estimate": call every physics step with the truth (for the sensors only).
  void Update(const MultirotorState& truth, double time_s);
  /// The filter's estimate now: what the flight controller knows.
  const EstimatedState& flight_estimate() const { return filter_.estimate(); }
  /// The latest estimate the mission has received.
  const EstimatedState& estimate() const { return published_; }
  /// The filter's estimate at time_s, interpolated between physics steps; clamped to the
  /// history kept (the last kHistory_s plus the latency).
  EstimatedState EstimateAt(double time_s) const;
  /// A GNSS fault: multiplies every GNSS error from now on.
  void SetGnssNoiseScale(double scale) { gnss_.SetNoiseScale(scale); }
  const EstimatorParams& params() const { return params_; }
  const NavigationFilter& filter() const { return filter_; }

  static constexpr double kHistory_s = 1.0;

 private:
  EstimatorParams params_;
  GnssReceiver gnss_;
  Imu imu_;
  NavigationFilter filter_;
  std::int64_t next_fix_ = 0;
  std::int64_t next_publish_ = 0;
  std::deque<EstimatedState> history_;
  EstimatedState published_;
};

}  // namespace talon::sim
