#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "perception/camera/pinhole_camera.hpp"
#include "perception/detection/colour_and_shape_detector.hpp"
#include "perception/detection/detector.hpp"
#include "perception/localisation/balloon_estimate.hpp"
#include "perception/localisation/balloon_localiser.hpp"
#include "perception/tracking/box_tracker.hpp"

namespace talon::perception {

/// How a detection that is only a box (no outline) is localised.
enum class BoxLocalisation {
  /// Segment the box for the detection's colour class and fit the blob's outline (a DNN
  /// whose class ids index the colour classes).
  kSegmentColour,
  /// From the box's size and the known diameter (BalloonLocaliser::LocaliseBox): a
  /// single-class DNN, whose balloons may be of any colour (white ones the colour classes miss).
  kBoxSize,
};

/// Parameters of BalloonPipeline.
struct BalloonPipelineParams {
  /// The colour detector's parameters; their colour classes also segment boxes that come
  /// without an outline (an injected DNN detector's class ids must index these colours).
  ColourAndShapeDetectorParams detector =
      ColourAndShapeDetectorParams::ForColours({"red", "green", "white"});
  BoxTrackerParams tracker;
  BalloonLocaliserParams localiser;
  /// Empty: the colour-and-shape detector. Otherwise the ONNX model DnnDetector runs
  /// (DnnDetectorParams::ForTalonModel, tools/training/); set box_localisation to kBoxSize
  /// for a single-class model.
  std::string dnn_model_path;
  BoxLocalisation box_localisation = BoxLocalisation::kSegmentColour;
  /// Localise tracks not matched this frame by segmenting their predicted box.
  bool localise_coasting_tracks = true;
  /// Report confirmed tracks only.
  bool confirmed_only = false;
};

/// One frame of perception, as the mission loop runs it: detect, track, localise, then
/// order by depth. Holds the tracker's state between frames; one instance per camera.
class BalloonPipeline {
 public:
  /// With the colour-and-shape detector, or the DnnDetector of params.dnn_model_path. Throws
  /// std::invalid_argument on bad parameters.
  BalloonPipeline(const CameraIntrinsics& intrinsics, BalloonPipelineParams params);

  /// With another detector (for example DnnDetector).
  BalloonPipeline(const CameraIntrinsics& intrinsics, BalloonPipelineParams params,
                  std::unique_ptr<Detector> detector);

  /// Processes one frame taken dt_s after the previous one, from camera pose X_WC, with an
  /// optional registered depth image (null for none) whose balloon depths are fused with the
  /// size-based ranges (BalloonLocaliser::SampleDepth, FuseDepth). The horizon prior is
  /// taken from X_WC. Returns the balloons in view, nearest first.
  const std::vector<BalloonEstimate>& Process(const cv::Mat& image_bgr, double dt_s,
                                              const Eigen::Isometry3d& X_WC,
                                              const RegisteredDepth* depth = nullptr);

  const std::vector<Detection>& detections() const { return detections_; }
  const std::vector<BalloonEstimate>& estimates() const { return estimates_; }
  const BoxTracker& tracker() const { return tracker_; }
  const PinholeCamera& camera() const { return camera_; }
  const BalloonLocaliser& localiser() const { return localiser_; }

 private:
  PinholeCamera camera_;
  BalloonPipelineParams params_;
  std::unique_ptr<Detector> detector_;
  ColourSegmenter segmenter_;
  BoxTracker tracker_;
  BalloonLocaliser localiser_;
  std::vector<Detection> detections_;
  std::vector<BalloonEstimate> estimates_;
};

}  // namespace talon::perception
