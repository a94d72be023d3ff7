#include "perception/pipeline/decode_image.hpp"

#include <climits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

namespace talon::perception {

cv::Mat DecodeImage(std::span<const std::uint8_t> bytes, const std::string& name) {
  // imdecode asserts on an empty buffer instead of returning no image.
  if (bytes.empty()) throw std::invalid_argument("cannot read image '" + name + "': it is empty");
  if (bytes.size() > static_cast<std::size_t>(INT_MAX)) {
    throw std::invalid_argument("cannot read image '" + name + "': larger than 2 GiB");
  }
  const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8UC1,
                       const_cast<std::uint8_t*>(bytes.data()));
  cv::Mat image;
  try {
    image = cv::imdecode(buffer, cv::IMREAD_COLOR);
  } catch (const cv::Exception& error) {
    // A header that declares a size past OpenCV's limits is an assertion, not an empty image.
    throw std::invalid_argument("cannot read image '" + name +
                                "': its header declares a size OpenCV refuses (" + error.err + ")");
  }
  if (image.empty()) {
    throw std::invalid_argument("cannot read image '" + name + "' (not a format OpenCV decodes)");
  }
  return image;
}

}  // namespace talon::perception
