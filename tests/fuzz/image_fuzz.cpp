// Fuzzes `talon detect`'s image path: perception::DecodeImage (OpenCV decodes the bytes, any
// format it reads) and, when they decode, the colour-and-shape detector and the balloon
// localiser as `talon detect` runs them by default (red, green and white presets; the image's
// own size at 90 degrees). std::invalid_argument is the expected rejection; anything else
// (a cv::Exception among them) is a finding.
// A header may declare any size, and OpenCV allocates what it declares (up to 2^30 pixels by
// default) before it reads a pixel: tools/fuzz runs this target with OPENCV_IO_MAX_IMAGE_PIXELS
// at 4 Mpixel (OpenCV reads it as it loads, before any code here runs), so that the fuzzer
// spends its time on images rather than on gigabyte allocations. DecodeImage refuses a larger
// image as it refuses one past the default limit.
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <opencv2/core/mat.hpp>
#include <span>
#include <stdexcept>

#include "perception/camera/camera_intrinsics.hpp"
#include "perception/camera/pinhole_camera.hpp"
#include "perception/detection/colour_and_shape_detector.hpp"
#include "perception/localisation/balloon_localiser.hpp"
#include "perception/pipeline/decode_image.hpp"
#include "perception/pipeline/detect_and_localise.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace talon::perception;
  static ColourAndShapeDetector detector(
      ColourAndShapeDetectorParams::ForColours({"red", "green", "white"}));
  try {
    const cv::Mat image = DecodeImage(std::span(data, size), "fuzz");
    const PinholeCamera camera(CameraIntrinsics::FromHorizontalFov(
        image.cols, image.rows, 90.0 * std::numbers::pi / 180.0));
    const BalloonLocaliser localiser(camera, BalloonLocaliserParams{});
    DetectAndLocalise(image, detector, localiser, detector.segmenter());
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
