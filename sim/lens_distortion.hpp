#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "perception/camera/pinhole_camera.hpp"
#include "sim/byte_gather.hpp"

namespace talon::sim {

/// Turns an ideal pinhole image into the image a real lens forms. The ideal camera has the
/// lens's focal lengths and is just large enough that every pixel of the lens's image looks
/// at a point of it; each lens pixel takes the ideal image at the pixel its ray meets there:
///   ideal_px = f * PixelToNormalised(lens_px) + c_ideal,
/// the nearest ideal pixel to it. The map is built once; each frame is one gather: by byte
/// permutes (ByteGather) where the machine has them, else by copying runs of pixels.
class LensDistortion {
 public:
  /// lens: the camera as calibrated (intrinsics with distortion).
  explicit LensDistortion(const perception::PinholeCamera& lens);

  /// The ideal pinhole camera to render with (no distortion).
  const perception::PinholeCamera& ideal() const { return ideal_; }
  /// Distorts ideal_image (the ideal camera's size) into image (the lens's size).
  void Apply(const cv::Mat& ideal_image, cv::Mat& image) const;

  /// From now on, the copies of runs, as on a machine without AVX-512 VBMI (a test compares
  /// the two).
  void UseRunsPath() { gather_.reset(); }

 private:
  perception::PinholeCamera ideal_;
  /// The lens pixels, row by row, in runs that take consecutive ideal pixels: a run of
  /// `pixels` lens pixels starts at the ideal image's byte `source`.
  struct Run {
    std::int32_t source = 0;
    std::int32_t pixels = 0;
  };
  std::vector<Run> runs_;
  std::optional<ByteGather> gather_;
  int width_px_ = 0;
  int height_px_ = 0;
};

}  // namespace talon::sim
