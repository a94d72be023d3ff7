#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "sim/camera_renderer.hpp"
#include "sim/camera_spec.hpp"
#include "sim/scene_view.hpp"
#include "tools/dataset/dataset_params.hpp"

namespace talon::tools {

/// One labelled balloon: its box in pixel-edge coordinates (Detection's convention: the
/// image spans [-0.5, width - 0.5]), clipped to the image, and what it was drawn as.
struct DatasetLabel {
  cv::Rect2d box_px;
  std::string colour_name;
  double range_m = 0.0;
  double diameter_m = 0.0;
  int balloon_index = 0;  ///< into DatasetSample::scene.balloons
};

/// Everything image i of a data set is drawn from: the camera, its pose and motion, the
/// scene, and the boxes the balloons' projections make. Made without rendering, so labels
/// can be rebuilt for images already on disk.
struct DatasetSample {
  int index = 0;
  bool negative = false;
  sim::CameraSpec camera;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  sim::CameraRenderer::Motion motion;
  sim::SceneView scene;
  std::uint64_t texture_seed = 0;
  std::uint64_t noise_seed = 0;
  std::vector<DatasetLabel> labels;
};

/// Draws image `index` of the data set from (params.seed, index) alone: sun and sky, fixed
/// exposure and sensor noise, camera height, heading, tilt and rotation (blur), then up to
/// max_balloons balloons of random colour, size and range placed in view (some cut by the
/// frame's edge; none overlapping another or hidden by a distractor) and distractors, often
/// of a balloon's colour. A negative image (index % 10 < negative_tenths) has distractors
/// and no balloon; a positive one has at least one labelled balloon.
DatasetSample DrawDatasetSample(const DatasetParams& params, int index);

/// Renders the sample with the simulator's own camera renderer (distortion, blur, noise).
cv::Mat RenderDatasetSample(const DatasetSample& sample);

/// The box a sphere of radius_m at p_CT (camera frame) images to through `camera` as the
/// simulator draws it (CameraRenderer::DrawSphere): a circle of radius f tan(asin(r / d))
/// about the centre's image in the ideal pinhole image, each of its points then taken through
/// the lens, so distortion is included. (The renderer leaves out the off-axis elongation of a
/// sphere's image; the labels follow the pixels, not the ellipse.) Unclipped; empty when the
/// sphere is not wholly in front of the camera.
cv::Rect2d SphereBox_px(const perception::PinholeCamera& camera, const Eigen::Vector3d& p_CT,
                        double radius_m);

}  // namespace talon::tools
