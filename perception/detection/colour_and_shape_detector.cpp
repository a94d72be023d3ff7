#include "perception/detection/colour_and_shape_detector.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <opencv2/core/persistence.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "perception/detection/non_max_suppression.hpp"

namespace talon::perception {
namespace {

// Daylight sky is bright in blue; dark bluish surroundings (shadow, water) are not sky.
constexpr double kMinSkyBlue = 120;

double BlueExcess(const cv::Scalar& bgr) {
  return bgr[0] - bgr[2];
}

// Minor over major axis of the ellipse with the contour polygon's second moments: the
// square root of the ratio of the central moment matrix's eigenvalues (closed form for
// 2x2, no fitting). 0 for a degenerate polygon.
double AxisRatio(const std::vector<cv::Point>& contour) {
  const cv::Moments m = cv::moments(contour);
  if (!(std::abs(m.m00) > 0)) return 0.0;
  const double a = m.mu20 / m.m00;
  const double b = m.mu11 / m.m00;
  const double c = m.mu02 / m.m00;
  const double mean = 0.5 * (a + c);
  const double spread = std::sqrt(0.25 * (a - c) * (a - c) + b * b);
  const double major = mean + spread;
  const double minor = mean - spread;
  return major > 0 && minor > 0 ? std::sqrt(minor / major) : 0.0;
}

void ReadDouble(const cv::FileNode& node, const char* key, double& value,
                const std::string& where) {
  const cv::FileNode child = node[key];
  if (child.empty()) return;
  if (!child.isReal() && !child.isInt()) {
    throw std::invalid_argument(where + ": key '" + key + "' must be a number");
  }
  value = static_cast<double>(child);
}

void ReadInt(const cv::FileNode& node, const char* key, int& value, const std::string& where) {
  const cv::FileNode child = node[key];
  if (child.empty()) return;
  if (!child.isInt()) throw std::invalid_argument(where + ": key '" + key + "' must be an integer");
  value = static_cast<int>(child);
}

}  // namespace

ColourAndShapeDetectorParams ColourAndShapeDetectorParams::ForColours(
    const std::vector<std::string>& names) {
  ColourAndShapeDetectorParams params;
  for (const auto& name : names)
    params.colours.push_back(ColourClassSpec::Preset(name));
  return params;
}

ColourAndShapeDetectorParams ColourAndShapeDetectorParams::FromFile(const std::string& path) {
  cv::FileStorage storage;
  try {
    storage.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception& error) {
    throw std::invalid_argument("detector config '" + path + "': cannot parse: " + error.msg);
  }
  if (!storage.isOpened()) {
    throw std::invalid_argument("detector config '" + path +
                                "': cannot open (expected a YAML or JSON file)");
  }
  ColourAndShapeDetectorParams params;
  const cv::FileNode root = storage.root();
  ReadInt(root, "coarse_stride", params.coarse_stride, path);
  ReadDouble(root, "min_diameter_px", params.min_diameter_px, path);
  ReadDouble(root, "max_diameter_px", params.max_diameter_px, path);
  ReadDouble(root, "min_circularity", params.min_circularity, path);
  ReadDouble(root, "min_convexity", params.min_convexity, path);
  ReadDouble(root, "min_axis_ratio", params.min_axis_ratio, path);
  ReadInt(root, "close_kernel_px", params.close_kernel_px, path);
  ReadInt(root, "region_margin_px", params.region_margin_px, path);
  const cv::FileNode colours = root["colours"];
  if (colours.empty() || !colours.isSeq()) {
    throw std::invalid_argument("detector config '" + path +
                                "': needs a list 'colours' of colour classes");
  }
  for (const cv::FileNode& node : colours) {
    if (node.isString()) {
      params.colours.push_back(ColourClassSpec::Preset(static_cast<std::string>(node)));
      continue;
    }
    ColourClassSpec spec;
    if (!node["preset"].empty()) spec = ColourClassSpec::Preset(node["preset"].string());
    if (!node["name"].empty()) spec.name = node["name"].string();
    const std::string where = path + ": colour '" + spec.name + "'";
    const cv::FileNode ranges = node["hsv_ranges"];
    if (!ranges.empty()) {
      spec.hsv_ranges.clear();
      for (const cv::FileNode& range : ranges) {
        if (!range.isSeq() || range.size() != 6) {
          throw std::invalid_argument(where +
                                      ": each hsv_ranges entry must be [h_min, h_max, s_min, "
                                      "s_max, v_min, v_max]");
        }
        spec.hsv_ranges.push_back({range[0].real(), range[1].real(), range[2].real(),
                                   range[3].real(), range[4].real(), range[5].real()});
      }
    }
    ReadDouble(node, "max_blue_excess", spec.max_blue_excess, where);
    ReadDouble(node, "min_local_contrast", spec.min_local_contrast, where);
    ReadDouble(node, "min_sky_blue_contrast", spec.min_sky_blue_contrast, where);
    params.colours.push_back(std::move(spec));
  }
  params.Validate();
  return params;
}

void ColourAndShapeDetectorParams::Validate() const {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("ColourAndShapeDetectorParams: " + what);
  };
  if (colours.empty()) fail("no colours given (expected at least one of red, green, white)");
  if (coarse_stride < 0 || coarse_stride > 8) fail("coarse_stride must be in 0 (auto)..8");
  if (!(min_diameter_px >= 1)) fail("min_diameter_px must be >= 1");
  if (!(max_diameter_px > min_diameter_px)) fail("max_diameter_px must exceed min_diameter_px");
  if (!(min_circularity >= 0 && min_circularity <= 1)) fail("min_circularity must be in [0, 1]");
  if (!(min_convexity >= 0 && min_convexity <= 1)) fail("min_convexity must be in [0, 1]");
  if (!(min_axis_ratio >= 0 && min_axis_ratio <= 1)) fail("min_axis_ratio must be in [0, 1]");
  if (close_kernel_px < 0 || close_kernel_px > 15) fail("close_kernel_px must be in 0..15");
  if (region_margin_px < 1) fail("region_margin_px must be >= 1");
}

void ColourAndShapeDetector::FindCoarseBlobs(cv::Mat& bits, int class_count,
                                             std::vector<CoarseBlob>& blobs,
                                             std::vector<cv::Point>& stack) {
  // 8-connected flood fill from each set pixel, clearing pixels as they are visited. Most
  // of a frame is sky or ground with no class bits, so the scan skips eight pixels at a
  // time and only balloon-sized regions are ever filled: much cheaper than labelling
  // every pixel as a general connected-components pass does.
  blobs.clear();
  const int rows = bits.rows;
  const int cols = bits.cols;
  for (int row = 0; row < rows; ++row) {
    std::uint8_t* line = bits.ptr<std::uint8_t>(row);
    int col = 0;
    while (col < cols) {
      if (col + 8 <= cols) {
        std::uint64_t word;
        std::memcpy(&word, line + col, sizeof(word));
        if (word == 0) {
          col += 8;
          continue;
        }
      }
      if (line[col] == 0) {
        ++col;
        continue;
      }
      CoarseBlob blob;
      int min_x = col, max_x = col, min_y = row, max_y = row;
      stack.clear();
      stack.emplace_back(col, row);
      auto visit = [&](int x, int y) {
        std::uint8_t& value = bits.at<std::uint8_t>(y, x);
        for (int c = 0; c < class_count; ++c)
          blob.votes[c] += (value >> c) & 1;
        value = 0;
        ++blob.area;
      };
      visit(col, row);
      while (!stack.empty()) {
        const cv::Point p = stack.back();
        stack.pop_back();
        min_x = std::min(min_x, p.x);
        max_x = std::max(max_x, p.x);
        min_y = std::min(min_y, p.y);
        max_y = std::max(max_y, p.y);
        for (int dy = -1; dy <= 1; ++dy) {
          const int y = p.y + dy;
          if (y < 0 || y >= rows) continue;
          const std::uint8_t* neighbours = bits.ptr<std::uint8_t>(y);
          for (int dx = -1; dx <= 1; ++dx) {
            const int x = p.x + dx;
            if (x < 0 || x >= cols || neighbours[x] == 0) continue;
            visit(x, y);
            stack.emplace_back(x, y);
          }
        }
      }
      blob.box = cv::Rect(min_x, min_y, max_x - min_x + 1, max_y - min_y + 1);
      blobs.push_back(blob);
      ++col;
    }
  }
}

ColourAndShapeDetector::ColourAndShapeDetector(ColourAndShapeDetectorParams params)
    : params_((params.Validate(), std::move(params))), segmenter_(params_.colours) {}

bool ColourAndShapeDetector::PassesContrastChecks(const SegmentedBlob& blob,
                                                  const ColourClassSpec& spec,
                                                  const DetectorContext& context) const {
  const cv::Scalar difference = blob.mean_inside_bgr - blob.mean_ring_bgr;
  const double contrast = std::sqrt(difference.dot(difference));
  if (contrast < spec.min_local_contrast) return false;
  if (spec.min_sky_blue_contrast <= 0) return true;
  bool against_sky = false;
  const double centre_row = blob.box_px.y + 0.5 * blob.box_px.height;
  if (std::isfinite(context.horizon_row_px)) {
    against_sky = centre_row < context.horizon_row_px;
  } else {
    // No horizon: judge by the surroundings; a bright bluish ring is sky.
    against_sky = BlueExcess(blob.mean_ring_bgr) > spec.max_blue_excess &&
                  blob.mean_ring_bgr[0] > kMinSkyBlue;
  }
  if (!against_sky) return true;
  return BlueExcess(blob.mean_ring_bgr) - BlueExcess(blob.mean_inside_bgr) >=
         spec.min_sky_blue_contrast;
}

std::vector<Detection> ColourAndShapeDetector::Detect(const cv::Mat& image_bgr,
                                                      const DetectorContext& context) {
  RequireBgrImage(image_bgr, "ColourAndShapeDetector::Detect");
  const int stride = params_.coarse_stride > 0
                         ? params_.coarse_stride
                         : std::clamp(static_cast<int>(std::lround(image_bgr.cols / 320.0)), 1, 8);
  segmenter_.ClassifySubsampled(image_bgr, stride, coarse_bits_);
  FindCoarseBlobs(coarse_bits_, segmenter_.class_count(), coarse_blobs_, flood_stack_);

  std::vector<Detection> detections;
  const double min_area_px2 =
      0.25 * std::numbers::pi * params_.min_diameter_px * params_.min_diameter_px;
  for (const CoarseBlob& coarse_blob : coarse_blobs_) {
    const cv::Rect& coarse = coarse_blob.box;
    // Size gates on the coarse blob, before any full-resolution work or fitting. A blob
    // smaller than min_diameter_px can still cover one coarse pixel, so the lower gate is
    // on its extent.
    const double extent_px = std::max(coarse.width, coarse.height) * stride;
    if (extent_px + stride < params_.min_diameter_px) continue;
    if (extent_px - stride > params_.max_diameter_px) continue;
    const int class_id =
        static_cast<int>(std::max_element(coarse_blob.votes.begin(),
                                          coarse_blob.votes.begin() + segmenter_.class_count()) -
                         coarse_blob.votes.begin());
    const ColourClassSpec& spec = segmenter_.spec(class_id);

    const int margin = params_.region_margin_px + stride;
    const cv::Rect region(coarse.x * stride - margin, coarse.y * stride - margin,
                          coarse.width * stride + 2 * margin, coarse.height * stride + 2 * margin);
    const bool needs_ring = spec.min_local_contrast > 0 || spec.min_sky_blue_contrast > 0;
    const auto blob = segmenter_.SegmentLargestBlob(image_bgr, region, class_id,
                                                    params_.close_kernel_px, needs_ring);
    if (!blob || blob->area_px2 < min_area_px2) continue;
    if (blob->box_px.width > params_.max_diameter_px ||
        blob->box_px.height > params_.max_diameter_px) {
      continue;
    }
    if (blob->circularity < params_.min_circularity || blob->convexity < params_.min_convexity) {
      continue;
    }
    if (AxisRatio(blob->contour_px) < params_.min_axis_ratio) continue;
    if (needs_ring && !PassesContrastChecks(*blob, spec, context)) continue;

    Detection detection;
    detection.box_px = blob->box_px;
    detection.class_id = class_id;
    detection.score = std::clamp(std::min(1.0, blob->circularity) * blob->convexity, 0.0, 1.0);
    detection.outline_px = blob->outline_px;
    detections.push_back(std::move(detection));
  }

  // A highlight can split one balloon into two coarse blobs that segment to the same
  // full-resolution blob: keep one.
  return NonMaxSuppression(std::move(detections), 0.5);
}

}  // namespace talon::perception
