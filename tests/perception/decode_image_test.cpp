#include "perception/pipeline/decode_image.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace talon::perception {
namespace {

// A 24-bit BMP whose header declares width x height but which holds a single pixel: 57 bytes
// (tests/fuzz/corpus/image_fuzz/regression_*.bmp are two of them).
std::vector<std::uint8_t> BmpHeader(std::int32_t width_px, std::int32_t height_px) {
  std::vector<std::uint8_t> bytes;
  auto put = [&bytes](std::uint32_t value, int size) {
    for (int i = 0; i < size; ++i)
      bytes.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
  };
  bytes.push_back('B');
  bytes.push_back('M');
  put(57, 4);  // file size
  put(0, 4);   // reserved
  put(54, 4);  // pixels start after the 14 + 40 header bytes
  put(40, 4);  // BITMAPINFOHEADER
  put(static_cast<std::uint32_t>(width_px), 4);
  put(static_cast<std::uint32_t>(height_px), 4);
  put(1, 2);   // planes
  put(24, 2);  // bits per pixel
  for (int i = 0; i < 6; ++i)
    put(0, 4);  // no compression, sizes, resolutions, palette
  for (std::uint8_t value : {0, 0, 255})
    bytes.push_back(value);
  return bytes;
}

// The message DecodeImage throws for `bytes`, or "" when it decodes them.
std::string DecodeError(const std::vector<std::uint8_t>& bytes) {
  try {
    DecodeImage(bytes, "x.img");
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(DecodeImage, DecodesAPngIntoBgr) {
  // given a 4x3 PNG, red in BGR
  std::vector<std::uint8_t> png;
  ASSERT_TRUE(cv::imencode(".png", cv::Mat(3, 4, CV_8UC3, cv::Scalar(0, 0, 255)), png));
  // when decoded
  const cv::Mat image = DecodeImage(png, "red.png");
  // then it has its size and colour, three 8-bit channels
  EXPECT_EQ(image.cols, 4);
  EXPECT_EQ(image.rows, 3);
  EXPECT_EQ(image.type(), CV_8UC3);
  EXPECT_EQ(image.at<cv::Vec3b>(1, 2), cv::Vec3b(0, 0, 255));
}

TEST(DecodeImage, RefusesEmptyAndUndecodableBytesNamingTheFile) {
  EXPECT_EQ(DecodeError({}), "cannot read image 'x.img': it is empty");
  EXPECT_EQ(DecodeError({'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'a', 'g', 'e'}),
            "cannot read image 'x.img' (not a format OpenCV decodes)");
}

// Found by tests/fuzz/image_fuzz: OpenCV asserts (cv::Exception) on a header wider than 2^20
// pixels instead of returning no image, so `talon detect` exited 1 with an OpenCV assertion.
TEST(DecodeImage, RefusesAHeaderWiderThanOpenCvReads) {
  EXPECT_EQ(DecodeError(BmpHeader(1 << 21, 1)),
            "cannot read image 'x.img': its header declares a size OpenCV refuses "
            "(static_cast<size_t>(size.width) <= CV_IO_MAX_IMAGE_WIDTH)");
}

TEST(DecodeImage, RefusesAHeaderDeclaringMorePixelsThanOpenCvReads) {
  // 10^10 pixels, past OpenCV's default 2^30: refused before anything is allocated
  EXPECT_EQ(DecodeError(BmpHeader(100000, 100000)),
            "cannot read image 'x.img': its header declares a size OpenCV refuses "
            "(pixels <= CV_IO_MAX_IMAGE_PIXELS)");
}

}  // namespace
}  // namespace talon::perception
