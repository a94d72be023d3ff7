#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace talon::nodes {

/// Where the spike's tip has been since an approach began, by the vehicle's estimate: how
/// close it came to a balloon is measured against the balloon's latest estimate, not against
/// wherever the estimate stood at each moment (a belief that slides onto the tip's path after
/// the tip has gone by was never reached).
class TipPath {
 public:
  /// Points closer than this to the last one kept add nothing the segments between kept
  /// points do not already cover (at 2.5 m/s a 20 Hz pose moves the tip 0.125 m).
  static constexpr double kMinStep_m = 0.05;
  /// Enough for 200 m of tip travel at kMinStep_m: an approach, its look back and more.
  static constexpr std::size_t kMaxPoints = 4096;

  void Restart() { points_W_.clear(); }
  /// The tip at p_WS. Beyond kMaxPoints later points are dropped, the approach's kept.
  void Add(const Eigen::Vector3d& p_WS);
  /// The least distance from p_W to the path (its segments); +infinity with no point.
  double DistanceTo_m(const Eigen::Vector3d& p_W) const;
  std::size_t size() const { return points_W_.size(); }

 private:
  std::vector<Eigen::Vector3d> points_W_;
};

}  // namespace talon::nodes
