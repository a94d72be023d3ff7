#include "sim/convex_fill.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "sim/level_blend.hpp"

namespace talon::sim {
namespace {

using Polygon = std::vector<Eigen::Vector2d>;

cv::Mat Filled(const Polygon& polygon, int width_px = 64, int height_px = 48) {
  cv::Mat image(height_px, width_px, CV_8UC3, cv::Scalar::all(0));
  FillConvexPolygon(image, polygon, cv::Scalar(10, 20, 30));
  return image;
}

bool IsFilled(const cv::Mat& image, int u, int v) {
  return image.at<cv::Vec3b>(v, u) == cv::Vec3b(10, 20, 30);
}

int FilledCount(const cv::Mat& image) {
  int n = 0;
  for (int v = 0; v < image.rows; ++v)
    for (int u = 0; u < image.cols; ++u)
      n += IsFilled(image, u, v) ? 1 : 0;
  return n;
}

TEST(FillConvexPolygon, ARectangleFillsThePixelsWhoseCentresItHolds) {
  // given a rectangle from x 1.5 to 10.5 and y 2.5 to 7.5 (pixel centres at integers)
  const cv::Mat image = Filled({{1.5, 2.5}, {10.5, 2.5}, {10.5, 7.5}, {1.5, 7.5}});
  // then columns 2..10 and rows 3..7 are filled: the centres on its left and top edges are
  // inside, those on its right and bottom are not
  EXPECT_EQ(FilledCount(image), 9 * 5);
  EXPECT_TRUE(IsFilled(image, 2, 3));
  EXPECT_TRUE(IsFilled(image, 10, 7));
  EXPECT_FALSE(IsFilled(image, 1, 3));
  EXPECT_FALSE(IsFilled(image, 11, 7));
  EXPECT_FALSE(IsFilled(image, 2, 8));
}

TEST(FillConvexPolygon, MatchesAPointInPolygonTestOnRandomConvexPolygons) {
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    // given a convex polygon: points on a circle at increasing angles (some off the image)
    const Eigen::Vector2d centre(-10.0 + 84.0 * unit(random), -10.0 + 68.0 * unit(random));
    const double radius = 0.5 + 30.0 * unit(random);
    const int sides = 3 + static_cast<int>(6 * unit(random));
    std::vector<double> angles;
    for (int k = 0; k < sides; ++k)
      angles.push_back(6.283185307179586 * unit(random));
    std::sort(angles.begin(), angles.end());
    Polygon polygon;
    for (double a : angles)
      polygon.push_back(centre + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
    if (trial % 2 == 1) std::reverse(polygon.begin(), polygon.end());
    // when filled
    const cv::Mat image = Filled(polygon);
    // then a pixel is filled exactly when its centre is on the inner side of every edge
    double area2 = 0.0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Eigen::Vector2d& a = polygon[i];
      const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
      area2 += a.x() * b.y() - b.x() * a.y();
    }
    for (int v = 0; v < image.rows; ++v) {
      for (int u = 0; u < image.cols; ++u) {
        bool inside = std::abs(area2) > 1e-9;
        for (std::size_t i = 0; i < polygon.size() && inside; ++i) {
          const Eigen::Vector2d& a = polygon[i];
          const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
          const double cross = (b.x() - a.x()) * (v - a.y()) - (b.y() - a.y()) * (u - a.x());
          inside = cross * area2 > 0.0;
        }
        ASSERT_EQ(IsFilled(image, u, v), inside) << "trial " << trial << " pixel " << u << "," << v;
      }
    }
  }
}

TEST(FillConvexPolygon, TwoTrianglesSharingADiagonalCoverTheSquareOnce) {
  // given a square with integer corners cut along its diagonal
  const Polygon first = {{4, 4}, {20, 4}, {20, 20}};
  const Polygon second = {{4, 4}, {20, 20}, {4, 20}};
  const cv::Mat a = Filled(first);
  const cv::Mat b = Filled(second);
  // then every pixel of the square is in exactly one of them (centres on the diagonal too)
  for (int v = 0; v < a.rows; ++v) {
    for (int u = 0; u < a.cols; ++u) {
      const bool in_square = u >= 4 && u < 20 && v >= 4 && v < 20;
      EXPECT_EQ(static_cast<int>(IsFilled(a, u, v)) + static_cast<int>(IsFilled(b, u, v)),
                in_square ? 1 : 0)
          << u << "," << v;
    }
  }
}

TEST(FillConvexPolygon, FarOffAndDegeneratePolygonsStayInsideTheImage) {
  // a polygon reaching millions of pixels out fills the whole image and nothing beyond
  EXPECT_EQ(FilledCount(Filled({{-1e9, -1e9}, {1e9, -1e9}, {1e9, 1e9}, {-1e9, 1e9}})), 64 * 48);
  // fewer than three points, a flat polygon, or one wholly off the image fill nothing
  EXPECT_EQ(FilledCount(Filled({{1, 1}, {30, 30}})), 0);
  EXPECT_EQ(FilledCount(Filled({{1, 5}, {30, 5}, {50, 5}})), 0);
  EXPECT_EQ(FilledCount(Filled({{100, 100}, {120, 100}, {120, 130}})), 0);
}

TEST(BlendConvexPolygon, MovesThePixelsItCoversTowardTheLevelByAlphaOver256) {
  // given a grey 200 image and the rectangle of the first test blended toward 100 at alpha 128
  cv::Mat image(48, 64, CV_8UC3, cv::Scalar::all(200));
  const Polygon rectangle = {{1.5, 2.5}, {10.5, 2.5}, {10.5, 7.5}, {1.5, 7.5}};
  BlendConvexPolygon(image, rectangle, 100, 128);
  // then its pixels read 200 + (100 - 200) * 128 / 256 = 150, every other pixel 200
  EXPECT_EQ(image.at<cv::Vec3b>(3, 2), cv::Vec3b(150, 150, 150));
  EXPECT_EQ(image.at<cv::Vec3b>(7, 10), cv::Vec3b(150, 150, 150));
  EXPECT_EQ(image.at<cv::Vec3b>(3, 1), cv::Vec3b(200, 200, 200));
  EXPECT_EQ(cv::countNonZero(image.reshape(1) == 150), 9 * 5 * 3);
}

TEST(BlendTowardsLevel, EachByteByItsOwnAlphaRoundedDown) {
  // 0 keeps the byte, 256 takes the level, and a step down rounds toward minus infinity
  std::uint8_t bytes[4] = {10, 10, 250, 7};
  const std::uint8_t alpha[4] = {0, 255, 64, 128};
  BlendTowardsLevel(0, alpha, bytes, 4);
  EXPECT_EQ(bytes[0], 10);
  EXPECT_EQ(bytes[1], 10 + ((0 - 10) * 255 >> 8));  // 10 - 10 = 0
  EXPECT_EQ(bytes[2], 250 - 63);                    // (-250 * 64) >> 8 = -62.5 -> -63
  EXPECT_EQ(bytes[3], 3);                           // (-7 * 128) >> 8 = -3.5 -> -4
}

TEST(FillConvexPolygon, RejectsAnImageThatIsNotThreeChannelBytes) {
  cv::Mat grey(8, 8, CV_8UC1);
  const Polygon triangle = {{0, 0}, {5, 0}, {0, 5}};
  EXPECT_ANY_THROW(FillConvexPolygon(grey, triangle, cv::Scalar::all(1)));
}

}  // namespace
}  // namespace talon::sim
