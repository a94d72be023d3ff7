#include "perception/detection/colour_segmenter.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "perception/cpu/cpu_features.hpp"
#include "perception/detection/class_lookup_avx512.hpp"

namespace talon::perception {
namespace {

std::vector<ColourClassSpec> ThreePresets() {
  return {ColourClassSpec::Preset("red"), ColourClassSpec::Preset("green"),
          ColourClassSpec::Preset("white")};
}

TEST(ColourSegmenter, SubsampledClassesAreEachPixelsLookUp) {
  // given an image of random colours, of a width that leaves a tail after the sixteens
  cv::Mat image(37, 83, CV_8UC3);
  cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(256));
  const ColourSegmenter segmenter(ThreePresets());
  for (const int stride : {1, 2, 3}) {
    // when it is classified every stride-th pixel
    cv::Mat bits;
    segmenter.ClassifySubsampled(image, stride, bits);
    // then each bit image pixel is the class of its pixel
    ASSERT_EQ(bits.rows, (image.rows + stride - 1) / stride);
    ASSERT_EQ(bits.cols, (image.cols + stride - 1) / stride);
    int wrong = 0;
    for (int row = 0; row < bits.rows; ++row) {
      for (int col = 0; col < bits.cols; ++col) {
        wrong += bits.at<std::uint8_t>(row, col) !=
                 segmenter.ClassBits(image.at<cv::Vec3b>(row * stride, col * stride));
      }
    }
    EXPECT_EQ(wrong, 0) << "stride " << stride;
  }
}

TEST(ColourSegmenter, VectorLookUpGivesTheScalarPathsBits) {
  if (!HasAvx512Vbmi()) GTEST_SKIP() << "no AVX-512 VBMI on this machine";
  // given a 640x480 image of random colours, and the segmenter both ways
  cv::Mat image(480, 640, CV_8UC3);
  cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(256));
  const ColourSegmenter vector(ThreePresets());
  ColourSegmenter scalar(ThreePresets());
  scalar.UseScalarPath();
  for (const int stride : {1, 2}) {
    // when each classifies it
    cv::Mat by_vector;
    cv::Mat by_scalar;
    vector.ClassifySubsampled(image, stride, by_vector);
    scalar.ClassifySubsampled(image, stride, by_scalar);
    // then the bits are the same
    EXPECT_EQ(cv::norm(by_vector, by_scalar, cv::NORM_INF), 0.0) << "stride " << stride;
  }
}

}  // namespace
}  // namespace talon::perception
