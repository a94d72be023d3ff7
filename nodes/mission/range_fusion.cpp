#include "nodes/mission/range_fusion.hpp"

#include <algorithm>
#include <cmath>

namespace talon::nodes {

int FuseRangeReadings(const std::vector<RangeReading>& readings, double image_time_s,
                      double pairing_s, const perception::BalloonLocaliserParams& localiser,
                      const Eigen::Isometry3d& X_WC,
                      std::vector<perception::BalloonEstimate>& estimates) {
  int fused = 0;
  for (perception::BalloonEstimate& estimate : estimates) {
    const RangeReading* best = nullptr;
    for (const RangeReading& reading : readings) {
      if (std::abs(reading.time_s - image_time_s) > pairing_s) continue;
      if (reading.range_m < localiser.min_depth_m || reading.range_m > localiser.max_depth_m) {
        continue;
      }
      const cv::Rect2d& box = estimate.box_px;
      const bool inside = reading.pixel.x() >= box.x && reading.pixel.x() <= box.x + box.width &&
                          reading.pixel.y() >= box.y && reading.pixel.y() <= box.y + box.height;
      if (inside && (best == nullptr || std::abs(reading.time_s - image_time_s) <
                                            std::abs(best->time_s - image_time_s))) {
        best = &reading;
      }
    }
    if (best == nullptr) continue;
    const double centre_range_m = best->range_m + 0.5 * localiser.diameter_m;
    estimate.range_m = centre_range_m;
    estimate.range_sigma_m = std::max(localiser.depth_sigma_floor_m,
                                      localiser.depth_sigma_per_m2 * best->range_m * best->range_m);
    estimate.p_CT = centre_range_m * estimate.o_CT;
    estimate.depth_fused = true;
    perception::BalloonLocaliser::ToWorld(X_WC, estimate);
    ++fused;
  }
  return fused;
}

}  // namespace talon::nodes
