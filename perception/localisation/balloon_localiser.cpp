#include "perception/localisation/balloon_localiser.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "perception/localisation/sphere_cone_fit.hpp"

namespace talon::perception {

void BalloonLocaliserParams::Validate() const {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("BalloonLocaliserParams: " + what);
  };
  if (!(diameter_m > 0 && std::isfinite(diameter_m))) {
    fail("diameter_m must be positive, got " + std::to_string(diameter_m));
  }
  if (!(min_depth_m >= 0 && max_depth_m > min_depth_m)) {
    fail("need 0 <= min_depth_m < max_depth_m");
  }
  if (!(depth_sigma_floor_m > 0) || !(depth_sigma_per_m2 >= 0)) {
    fail("depth_sigma_floor_m must be positive and depth_sigma_per_m2 non-negative");
  }
  if (!(depth_core_fraction > 0 && depth_core_fraction <= 1)) {
    fail("depth_core_fraction must be in (0, 1]");
  }
  if (!(depth_min_valid_fraction >= 0 && depth_min_valid_fraction <= 1)) {
    fail("depth_min_valid_fraction must be in [0, 1]");
  }
  if (!(depth_min_inside_fraction > 0 && depth_min_inside_fraction <= 1)) {
    fail("depth_min_inside_fraction must be in (0, 1]");
  }
  if (!(depth_refute_excess_fraction >= 0 && std::isfinite(depth_refute_excess_fraction))) {
    fail("depth_refute_excess_fraction must be finite and non-negative");
  }
  if (!(outline_sigma_px > 0)) fail("outline_sigma_px must be positive");
  if (!(region_growth >= 0 && region_growth <= 2)) fail("region_growth must be in [0, 2]");
  if (min_outline_points < 5) fail("min_outline_points must be at least 5");
  if (!(box_edge_sigma_px > 0 && std::isfinite(box_edge_sigma_px))) {
    fail("box_edge_sigma_px must be positive");
  }
}

BalloonLocaliser::BalloonLocaliser(const PinholeCamera& camera, BalloonLocaliserParams params)
    : camera_(camera), params_((params.Validate(), params)) {}

std::optional<BalloonEstimate> BalloonLocaliser::LocaliseOutline(
    const std::vector<cv::Point2f>& outline_px, const std::optional<DepthReading>& depth) const {
  if (static_cast<int>(outline_px.size()) < params_.min_outline_points) return std::nullopt;
  std::vector<Eigen::Vector3d> rays_C;
  rays_C.reserve(outline_px.size());
  for (const auto& point : outline_px) {
    rays_C.push_back(camera_.PixelToRay_C(Eigen::Vector2d(point.x, point.y)));
  }
  const auto cone = FitSphereCone(rays_C);
  if (!cone || !(cone->half_angle_rad > 0)) return std::nullopt;

  BalloonEstimate estimate;
  const double radius_m = 0.5 * params_.diameter_m;
  const double sin_a = std::sin(cone->half_angle_rad);
  estimate.o_CT = cone->axis_C;
  estimate.vision_range_m = radius_m / sin_a;
  estimate.range_m = estimate.vision_range_m;
  // sigma of a from the fit residual over the points, floored by pixel quantisation;
  // dL/da = -R cos(a) / sin(a)^2, so sigma_L = L * sigma_a / tan(a).
  const double pixel_rad = params_.outline_sigma_px / camera_.intrinsics().fx_px;
  const double point_sigma_rad = std::max(cone->residual_rad, pixel_rad);
  const double angle_sigma_rad = point_sigma_rad / std::sqrt(0.5 * cone->ray_count);
  estimate.range_sigma_m = estimate.range_m * angle_sigma_rad / std::tan(cone->half_angle_rad);
  estimate.bearing_sigma_rad = angle_sigma_rad;
  estimate.outline_points = cone->ray_count;
  estimate.p_CT = estimate.range_m * estimate.o_CT;

  float min_x = outline_px[0].x, max_x = min_x, min_y = outline_px[0].y, max_y = min_y;
  for (const auto& point : outline_px) {
    min_x = std::min(min_x, point.x);
    max_x = std::max(max_x, point.x);
    min_y = std::min(min_y, point.y);
    max_y = std::max(max_y, point.y);
  }
  estimate.box_px = cv::Rect2d(min_x, min_y, max_x - min_x, max_y - min_y);
  if (depth) FuseDepth(*depth, estimate);
  return estimate;
}

void BalloonLocaliser::FuseDepth(const DepthReading& depth, BalloonEstimate& estimate) const {
  if (!std::isfinite(depth.depth_m) || depth.depth_m < params_.min_depth_m ||
      depth.depth_m > params_.max_depth_m || !(estimate.o_CT.z() > 0)) {
    return;
  }
  // The centre ray meets the sphere's near surface at L - R, at depth (L - R) * o_z.
  const double radius_m = 0.5 * params_.diameter_m;
  const double depth_range_m = depth.depth_m / estimate.o_CT.z() + radius_m;
  const double depth_sigma_m =
      std::isfinite(depth.sigma_m) && depth.sigma_m > 0
          ? depth.sigma_m
          : std::max(params_.depth_sigma_floor_m,
                     params_.depth_sigma_per_m2 * depth.depth_m * depth.depth_m);
  const double sigma_range_depth_m = depth_sigma_m / estimate.o_CT.z();
  // Inverse-variance weighting of the two ranges along the same ray.
  const double w_vision = 1.0 / (estimate.range_sigma_m * estimate.range_sigma_m);
  const double w_depth = 1.0 / (sigma_range_depth_m * sigma_range_depth_m);
  estimate.range_m = (w_vision * estimate.range_m + w_depth * depth_range_m) / (w_vision + w_depth);
  estimate.range_sigma_m = 1.0 / std::sqrt(w_vision + w_depth);
  estimate.p_CT = estimate.range_m * estimate.o_CT;
  estimate.depth_fused = true;
}

std::optional<BalloonEstimate> BalloonLocaliser::LocaliseInBox(
    const cv::Mat& image_bgr, const cv::Rect2d& box_px, int class_id,
    const ColourSegmenter& segmenter, const std::optional<DepthReading>& depth) const {
  const double grow_x = params_.region_growth * box_px.width + 2.0;
  const double grow_y = params_.region_growth * box_px.height + 2.0;
  const cv::Rect region(static_cast<int>(std::floor(box_px.x - grow_x)),
                        static_cast<int>(std::floor(box_px.y - grow_y)),
                        static_cast<int>(std::ceil(box_px.width + 2 * grow_x)) + 1,
                        static_cast<int>(std::ceil(box_px.height + 2 * grow_y)) + 1);
  const auto blob = segmenter.SegmentLargestBlob(image_bgr, region, class_id, 3);
  if (!blob) return std::nullopt;
  auto estimate = LocaliseOutline(blob->outline_px, depth);
  if (!estimate) return std::nullopt;
  estimate->box_px = blob->box_px;
  estimate->class_id = class_id;
  return estimate;
}

std::optional<BalloonEstimate> BalloonLocaliser::LocaliseBox(
    const cv::Rect2d& box_px, const std::optional<DepthReading>& depth) const {
  if (!(box_px.width > 0 && box_px.height > 0)) return std::nullopt;
  const double u0 = box_px.x;
  const double u1 = box_px.x + box_px.width;
  const double v0 = box_px.y;
  const double v1 = box_px.y + box_px.height;
  const double uc = 0.5 * (u0 + u1);
  const double vc = 0.5 * (v0 + v1);
  const auto half_angle = [this](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const double c = camera_.PixelToRay_C(a).dot(camera_.PixelToRay_C(b));
    return 0.5 * std::acos(std::clamp(c, -1.0, 1.0));
  };
  const double a = std::max(half_angle({u0, vc}, {u1, vc}), half_angle({uc, v0}, {uc, v1}));
  if (!(a > 0 && a < 1.5)) return std::nullopt;
  BalloonEstimate estimate;
  estimate.o_CT = camera_.PixelToRay_C({uc, vc});
  estimate.vision_range_m = 0.5 * params_.diameter_m / std::sin(a);
  estimate.range_m = estimate.vision_range_m;
  // a is half the angle between two edges, each box_edge_sigma_px uncertain.
  const double edge_rad = params_.box_edge_sigma_px / camera_.intrinsics().fx_px;
  const double angle_sigma_rad = edge_rad / std::sqrt(2.0);
  estimate.range_sigma_m = estimate.range_m * angle_sigma_rad / std::tan(a);
  estimate.bearing_sigma_rad = edge_rad;
  estimate.p_CT = estimate.range_m * estimate.o_CT;
  estimate.box_px = box_px;
  if (depth) FuseDepth(*depth, estimate);
  return estimate;
}

std::optional<DepthReading> BalloonLocaliser::SampleDepth(const RegisteredDepth& depth,
                                                          const Eigen::Isometry3d& X_WC,
                                                          const BalloonEstimate& estimate) const {
  const cv::Mat& image = depth.depth_m;
  const CameraIntrinsics& k = depth.intrinsics;
  if (image.empty() || image.type() != CV_32FC1 || image.cols != k.width_px ||
      image.rows != k.height_px || !(estimate.vision_range_m > 0)) {
    return std::nullopt;
  }
  const double radius_m = 0.5 * params_.diameter_m;
  // From inside the balloon's sphere the core would span every direction.
  if (!(estimate.vision_range_m > radius_m)) return std::nullopt;
  const Eigen::Isometry3d X_DC = depth.X_WC.inverse() * X_WC;
  const Eigen::Vector3d p_DT = X_DC * (estimate.vision_range_m * estimate.o_CT);
  if (!(p_DT.z() > radius_m)) return std::nullopt;
  // The depth image is an ideal pinhole: its pixels are its normalised coordinates scaled.
  const double u_c = k.cx_px + k.fx_px * p_DT.x() / p_DT.z();
  const double v_c = k.cy_px + k.fy_px * p_DT.y() / p_DT.z();
  const double tan_a = std::tan(std::asin(radius_m / estimate.vision_range_m));
  const double r_u = params_.depth_core_fraction * k.fx_px * tan_a;
  const double r_v = params_.depth_core_fraction * k.fy_px * tan_a;
  std::vector<float> values;
  double core_pixels = 0.0;
  int pixels = 0;  // of the core, inside the image
  const auto take = [&](int row, int col) {
    if (row < 0 || row >= image.rows || col < 0 || col >= image.cols) return;
    ++pixels;
    const float value = image.at<float>(row, col);
    if (std::isfinite(value) && value >= params_.min_depth_m && value <= params_.max_depth_m) {
      values.push_back(value);
    }
  };
  if (r_u < 0.5 || r_v < 0.5) {
    // A core smaller than a pixel: the pixel it falls in.
    core_pixels = 1.0;
    take(static_cast<int>(std::lround(v_c)), static_cast<int>(std::lround(u_c)));
  } else {
    // A core much larger than the image (a balloon a hair's breadth from the camera spans
    // millions of pixels) is visited only inside the image, the rest counted by its area.
    const bool huge = (2.0 * r_u) * (2.0 * r_v) > 4.0 * image.rows * image.cols;
    if (huge) core_pixels = std::numbers::pi * r_u * r_v;
    const double row_first = huge ? std::max(std::ceil(v_c - r_v), 0.0) : std::ceil(v_c - r_v);
    const double row_last = huge ? std::min(v_c + r_v, image.rows - 1.0) : v_c + r_v;
    const double col_first = huge ? std::max(std::ceil(u_c - r_u), 0.0) : std::ceil(u_c - r_u);
    const double col_last = huge ? std::min(u_c + r_u, image.cols - 1.0) : u_c + r_u;
    for (double row = row_first; row <= row_last; ++row) {
      for (double col = col_first; col <= col_last; ++col) {
        const double du = (col - u_c) / r_u;
        const double dv = (row - v_c) / r_v;
        if (du * du + dv * dv > 1.0) continue;
        if (!huge) core_pixels += 1.0;
        take(static_cast<int>(row), static_cast<int>(col));
      }
    }
  }
  if (values.empty() || values.size() < params_.depth_min_valid_fraction * pixels) {
    if (pixels == 0 || pixels < params_.depth_min_inside_fraction * core_pixels) {
      return std::nullopt;
    }
    DepthReading nothing_in_range;
    nothing_in_range.depth_m = std::numeric_limits<double>::infinity();
    return nothing_in_range;
  }
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  // The surface at that depth on the centre ray in D is the centre's range less R there; the
  // centre it implies, seen from C, has the range FuseDepth must recover: depth_C / o_z + R.
  const Eigen::Vector3d o_DT = p_DT.normalized();
  const Eigen::Vector3d p_DT_depth = o_DT * (values[values.size() / 2] / o_DT.z() + radius_m);
  const double range_C_m = (X_DC.inverse() * p_DT_depth).norm();
  DepthReading reading;
  reading.depth_m = (range_C_m - radius_m) * estimate.o_CT.z();
  return reading;
}

bool BalloonLocaliser::RefutedByDepth(const DepthReading& depth,
                                      const BalloonEstimate& estimate) const {
  if (std::isnan(depth.depth_m) || !(estimate.vision_range_m > 0) || !(estimate.o_CT.z() > 0)) {
    return false;
  }
  const double radius_m = 0.5 * params_.diameter_m;
  const auto sigma_at = [&](double depth_m) {
    return std::isfinite(depth.sigma_m) && depth.sigma_m > 0
               ? depth.sigma_m
               : std::max(params_.depth_sigma_floor_m,
                          params_.depth_sigma_per_m2 * depth_m * depth_m);
  };
  // The least depth the reading allows: three of its standard deviations short of it. With
  // nothing within the span most of the core reads beyond max_depth_m, so its median does too:
  // one standard deviation short of the span's end.
  const double least_depth_m = std::isinf(depth.depth_m)
                                   ? params_.max_depth_m - sigma_at(params_.max_depth_m)
                                   : depth.depth_m - 3.0 * sigma_at(depth.depth_m);
  const double least_range_m = least_depth_m / estimate.o_CT.z() + radius_m;
  return least_range_m > (1.0 + params_.depth_refute_excess_fraction) * estimate.vision_range_m;
}

void BalloonLocaliser::ToWorld(const Eigen::Isometry3d& X_WC, BalloonEstimate& estimate) {
  estimate.p_WT = X_WC * estimate.p_CT;
  estimate.p_WC = X_WC.translation();
}

void BalloonLocaliser::OrderByDepth(std::vector<BalloonEstimate>& estimates) {
  std::sort(estimates.begin(), estimates.end(),
            [](const BalloonEstimate& a, const BalloonEstimate& b) {
              if (a.p_CT.z() != b.p_CT.z()) return a.p_CT.z() < b.p_CT.z();
              return a.track_id < b.track_id;
            });
}

}  // namespace talon::perception
