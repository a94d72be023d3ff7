#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <vector>

#include "perception/camera/pinhole_camera.hpp"
#include "perception/detection/colour_segmenter.hpp"
#include "perception/localisation/balloon_estimate.hpp"
#include "perception/localisation/registered_depth.hpp"

namespace talon::perception {

/// A depth reading for one balloon, RealSense convention: the depth (z along the optical
/// axis, not the range) of the surface seen at the balloon's centre pixel, from a depth
/// camera registered to the colour camera. +infinity: the depth camera saw the balloon's
/// place and found no surface there within its span (SampleDepth), so whatever was seen is
/// further than max_depth_m.
struct DepthReading {
  double depth_m = std::numeric_limits<double>::quiet_NaN();
  /// One standard deviation; NaN: use the localiser's model.
  double sigma_m = std::numeric_limits<double>::quiet_NaN();
};

/// Parameters of BalloonLocaliser.
struct BalloonLocaliserParams {
  double diameter_m = 0.45;  ///< MBZIRC 2020 balloons are about 45 cm
  /// Depth readings are trusted within this span only (RealSense D435: 0.28 to 10 m).
  double min_depth_m = 0.28;
  double max_depth_m = 10.0;
  /// Depth noise model when a reading has no sigma: sigma = max(floor, k * depth^2); a D435
  /// at 848 px across 87 degrees (fx 447 px), 50 mm baseline and 0.08 px subpixel error has
  /// k = 0.08 / (447 * 0.05) = 0.0036 per metre.
  double depth_sigma_floor_m = 0.01;
  double depth_sigma_per_m2 = 0.0036;
  /// A balloon's depth is read inside its projected disc shrunk to this fraction of its
  /// radius, so that rim pixels seeing the pole or the background do not count ...
  double depth_core_fraction = 0.6;
  /// ... and only when at least this fraction of that core holds valid depths.
  double depth_min_valid_fraction = 0.25;
  /// A core at least this much inside the depth image yet with too few valid depths reads as
  /// "nothing within max_depth_m" (+infinity), not as "no reading".
  double depth_min_inside_fraction = 0.9;
  /// A depth camera sees a 45 cm balloon wherever its size puts it in range; when the depth
  /// reading puts the thing further than its size does by more than this fraction (beyond
  /// 3 sigma of the reading), it is larger than a balloon, and further off: green clutter (a
  /// board, a bin) whose outline passed for round. Size-based ranges of real balloons are
  /// within a few percent; clutter mistaken for one comes out two to three times too near.
  double depth_refute_excess_fraction = 0.15;
  /// Angular uncertainty floor of an outline point, in pixels (quantisation).
  double outline_sigma_px = 0.3;
  /// How much a box is grown on each side before it is segmented (fraction of its size).
  double region_growth = 0.3;
  int min_outline_points = 8;
  /// One standard deviation of each edge of a box that comes without an outline (a DNN's
  /// regression is looser than an outline's sub-pixel edge), for LocaliseBox.
  double box_edge_sigma_px = 1.5;

  /// Throws std::invalid_argument naming the first bad field.
  void Validate() const;
};

/// Balloon position from its image outline and known diameter, optionally fused with a
/// depth reading. The outline's undistorted rays are fitted with the sphere's tangent cone
/// (FitSphereCone), giving the ray to the centre o_CT and the half angle a; then
/// L = (diameter / 2) / sin(a) and p_CT = L * o_CT, which stays unbiased off axis where a
/// circle or box fit is not.
class BalloonLocaliser {
 public:
  /// Throws std::invalid_argument on bad parameters.
  BalloonLocaliser(const PinholeCamera& camera, BalloonLocaliserParams params);

  /// From outline points (distorted pixels, as detected). nullopt with too few points or
  /// a degenerate fit.
  std::optional<BalloonEstimate> LocaliseOutline(
      const std::vector<cv::Point2f>& outline_px,
      const std::optional<DepthReading>& depth = {}) const;

  /// Segments `box_px` (grown by region_growth) of the image for `class_id` and localises
  /// the largest blob found there. For boxes without an outline (DNN detections, coasting
  /// tracks).
  std::optional<BalloonEstimate> LocaliseInBox(const cv::Mat& image_bgr, const cv::Rect2d& box_px,
                                               int class_id, const ColourSegmenter& segmenter,
                                               const std::optional<DepthReading>& depth = {}) const;

  /// From a box alone (a DNN detection, no outline, no colour to segment): the balloon's
  /// angular size from the undistorted rays through the midpoints of the box's opposite
  /// edges, 2a = the angle between them, across and down; a box cut by the frame's edge loses
  /// extent across that edge only, so the larger of the two is taken. Then L = (D / 2) / sin(a)
  /// along the ray through the box's centre, sigma_L = L * sigma_a / tan(a) with sigma_a from
  /// box_edge_sigma_px. nullopt for an empty box.
  std::optional<BalloonEstimate> LocaliseBox(const cv::Rect2d& box_px,
                                             const std::optional<DepthReading>& depth = {}) const;
  /// The depth of a balloon's near surface from a registered depth image. The estimate's
  /// vision centre is moved into the depth exposure's camera frame D (X_DC = X_WD^-1 * X_WC,
  /// both poses estimated) and projected through the depth intrinsics; the reading is the
  /// median of the valid depths (finite, within [min_depth_m, max_depth_m]) at the pixels
  /// inside the balloon's disc there shrunk to depth_core_fraction, its radius f * tan(a)
  /// from the measured half angle a (so a wrong vision range does not resize it). It is
  /// returned as FuseDepth takes it: the depth in C of the near surface on the estimate's
  /// centre ray. nullopt when the image is empty, not CV_32FC1, not of the intrinsics' size,
  /// the balloon is not in front of it, or fewer than depth_min_valid_fraction of the core's
  /// pixels are valid; a reading of +infinity when the core lies at least
  /// depth_min_inside_fraction inside the image but too few of its pixels are valid (no
  /// surface within [min_depth_m, max_depth_m] there: stereo's own dropouts are a few
  /// percent of pixels).
  std::optional<DepthReading> SampleDepth(const RegisteredDepth& depth,
                                          const Eigen::Isometry3d& X_WC,
                                          const BalloonEstimate& estimate) const;

  /// Fuses a depth reading into a vision-only estimate (as LocaliseOutline returns
  /// without depth): the reading becomes a range along the estimate's centre ray,
  /// L_depth = depth / o_z + R, weighted by inverse variance with the vision range. Readings
  /// outside [min_depth_m, max_depth_m] or not finite are ignored.
  void FuseDepth(const DepthReading& depth, BalloonEstimate& estimate) const;

  /// Whether a depth reading shows that a vision-only estimate is not a balloon: the
  /// reading puts it further than (1 + depth_refute_excess_fraction) times its size-based
  /// range, beyond three of the reading's standard deviations. A reading of +infinity puts it
  /// at max_depth_m or more. A reading nearer than the size-based range refutes nothing (a
  /// net's cords or a pole in front).
  bool RefutedByDepth(const DepthReading& depth, const BalloonEstimate& estimate) const;

  /// Fills p_WT = X_WC * p_CT and the camera centre p_WC.
  static void ToWorld(const Eigen::Isometry3d& X_WC, BalloonEstimate& estimate);

  /// Sorts nearest first by depth (z in C), ties by track id, so "the nearest balloon" is
  /// element 0.
  static void OrderByDepth(std::vector<BalloonEstimate>& estimates);

  const BalloonLocaliserParams& params() const { return params_; }
  const PinholeCamera& camera() const { return camera_; }

 private:
  PinholeCamera camera_;
  BalloonLocaliserParams params_;
};

}  // namespace talon::perception
