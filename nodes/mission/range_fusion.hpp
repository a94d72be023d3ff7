#pragma once

#include <vector>

#include "nodes/platform/platform.hpp"
#include "perception/localisation/balloon_estimate.hpp"
#include "perception/localisation/balloon_localiser.hpp"

namespace talon::nodes {

/// Replaces the vision range of each estimate by a depth reading whose pixel lies in its box
/// (taken within pairing_s of the image), when the reading is within the sensor's trusted
/// span: the centre is the reading plus the known radius along the estimate's ray, and the
/// world position is recomputed from X_WC. Returns how many estimates took a reading.
int FuseRangeReadings(const std::vector<RangeReading>& readings, double image_time_s,
                      double pairing_s, const perception::BalloonLocaliserParams& localiser,
                      const Eigen::Isometry3d& X_WC,
                      std::vector<perception::BalloonEstimate>& estimates);

}  // namespace talon::nodes
