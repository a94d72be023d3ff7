#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <span>

namespace talon::sim {

/// Fills a convex polygon (vertices in pixels, either winding) into a CV_8UC3 image with one
/// colour: pixel (u, v), whose centre is at (u, v), is filled when its centre is inside, edges
/// that face up or left included, so polygons sharing an edge neither overlap nor leave a gap.
/// Every polygon the renderer fills (ground, patches, tracks, nets' coverage) is convex after
/// clipping; cv::fillPoly handles any polygon and costs several times more per small one (it
/// sorts an edge table and copies three bytes a step).
void FillConvexPolygon(cv::Mat& image, std::span<const Eigen::Vector2d> vertices_px,
                       const cv::Scalar& colour);

/// The same pixels as FillConvexPolygon, each channel moved towards level by alpha / 256:
/// p += (level - p) * alpha / 256 (rounded down), what a see-through mesh of that coverage
/// does to the scene behind it.
void BlendConvexPolygon(cv::Mat& image, std::span<const Eigen::Vector2d> vertices_px, int level,
                        int alpha);

}  // namespace talon::sim
