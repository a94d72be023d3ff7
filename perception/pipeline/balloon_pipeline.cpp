#include "perception/pipeline/balloon_pipeline.hpp"

#include <stdexcept>
#include <string>

#include "perception/detection/dnn_detector.hpp"

namespace talon::perception {

namespace {

std::unique_ptr<Detector> MakeDetector(const BalloonPipelineParams& params) {
  if (params.dnn_model_path.empty())
    return std::make_unique<ColourAndShapeDetector>(params.detector);
  return std::make_unique<DnnDetector>(DnnDetectorParams::ForTalonModel(params.dnn_model_path));
}

}  // namespace

BalloonPipeline::BalloonPipeline(const CameraIntrinsics& intrinsics, BalloonPipelineParams params)
    : BalloonPipeline(intrinsics, params, MakeDetector(params)) {}

BalloonPipeline::BalloonPipeline(const CameraIntrinsics& intrinsics, BalloonPipelineParams params,
                                 std::unique_ptr<Detector> detector)
    : camera_(intrinsics),
      params_(std::move(params)),
      detector_(std::move(detector)),
      segmenter_((params_.detector.Validate(), params_.detector.colours)),
      tracker_(params_.tracker),
      localiser_(camera_, params_.localiser) {
  if (!detector_) throw std::invalid_argument("BalloonPipeline: detector must not be null");
}

const std::vector<BalloonEstimate>& BalloonPipeline::Process(const cv::Mat& image_bgr, double dt_s,
                                                             const Eigen::Isometry3d& X_WC,
                                                             const RegisteredDepth* depth) {
  RequireBgrImage(image_bgr, "BalloonPipeline::Process");
  const auto& k = camera_.intrinsics();
  if (image_bgr.cols != k.width_px || image_bgr.rows != k.height_px) {
    throw std::invalid_argument("BalloonPipeline::Process: image is " +
                                std::to_string(image_bgr.cols) + "x" +
                                std::to_string(image_bgr.rows) + ", camera expects " +
                                std::to_string(k.width_px) + "x" + std::to_string(k.height_px));
  }
  const DetectorContext context = DetectorContext::FromCameraAttitude(camera_, X_WC.linear());
  detections_ = detector_->Detect(image_bgr, context);
  tracker_.Step(detections_, dt_s);

  estimates_.clear();
  for (const BoxTrack& track : tracker_.tracks()) {
    if (params_.confirmed_only && !track.confirmed) continue;
    std::optional<BalloonEstimate> estimate;
    const bool has_outline =
        track.detection_index >= 0 && !detections_[track.detection_index].outline_px.empty();
    if (has_outline) {
      estimate = localiser_.LocaliseOutline(detections_[track.detection_index].outline_px);
      if (estimate) estimate->box_px = detections_[track.detection_index].box_px;
    } else if (track.detection_index >= 0 || params_.localise_coasting_tracks) {
      const cv::Rect2d box =
          track.detection_index >= 0 ? detections_[track.detection_index].box_px : track.box_px;
      if (params_.box_localisation == BoxLocalisation::kBoxSize) {
        estimate = localiser_.LocaliseBox(box);
      } else if (track.class_id >= 0 && track.class_id < segmenter_.class_count()) {
        estimate = localiser_.LocaliseInBox(image_bgr, box, track.class_id, segmenter_);
      }
    }
    if (!estimate) continue;
    if (depth != nullptr) {
      if (const auto reading = localiser_.SampleDepth(*depth, X_WC, *estimate)) {
        if (localiser_.RefutedByDepth(*reading, *estimate)) {
          estimate->depth_refuted = true;
          estimate->depth_refuting_range_m = reading->depth_m / estimate->o_CT.z();
        } else {
          localiser_.FuseDepth(*reading, *estimate);
        }
      }
    }
    estimate->track_id = track.id;
    estimate->class_id = track.class_id;
    estimate->confirmed = track.confirmed;
    BalloonLocaliser::ToWorld(X_WC, *estimate);
    estimates_.push_back(*estimate);
  }
  BalloonLocaliser::OrderByDepth(estimates_);
  return estimates_;
}

}  // namespace talon::perception
