#include "tools/mission/perception_config.hpp"

#include <stdexcept>

#include "tools/mission/param_section.hpp"

namespace talon::tools {
namespace {

using perception::BalloonLocaliserParams;
using perception::BalloonPipelineParams;
using perception::BoxKalmanParams;
using perception::BoxTrackerParams;
using perception::ColourAndShapeDetectorParams;

// One row per scalar field: a new field without a row here cannot be configured.
const std::vector<ParamField<ColourAndShapeDetectorParams>>& DetectorFields() {
  using P = ColourAndShapeDetectorParams;
  static const std::vector<ParamField<P>> fields = {
      {"coarse_stride", &P::coarse_stride},     {"min_diameter_px", &P::min_diameter_px},
      {"max_diameter_px", &P::max_diameter_px}, {"min_circularity", &P::min_circularity},
      {"min_convexity", &P::min_convexity},     {"min_axis_ratio", &P::min_axis_ratio},
      {"close_kernel_px", &P::close_kernel_px}, {"region_margin_px", &P::region_margin_px},
  };
  return fields;
}

const std::vector<ParamField<BoxTrackerParams>>& TrackerFields() {
  using P = BoxTrackerParams;
  static const std::vector<ParamField<P>> fields = {
      {"gate_px", &P::gate_px},         {"gate_size_factor", &P::gate_size_factor},
      {"gate_sigmas", &P::gate_sigmas}, {"max_age", &P::max_age},
      {"min_hits", &P::min_hits},       {"match_class", &P::match_class},
  };
  return fields;
}

const std::vector<ParamField<BoxKalmanParams>>& BoxFilterFields() {
  using P = BoxKalmanParams;
  static const std::vector<ParamField<P>> fields = {
      {"centre_accel_std_px_s2", &P::centre_accel_std_px_s2},
      {"size_accel_std_px_s2", &P::size_accel_std_px_s2},
      {"centre_measurement_std_px", &P::centre_measurement_std_px},
      {"size_measurement_std_px", &P::size_measurement_std_px},
      {"initial_rate_std_px_s", &P::initial_rate_std_px_s},
  };
  return fields;
}

const std::vector<ParamField<BalloonLocaliserParams>>& LocaliserFields() {
  using P = BalloonLocaliserParams;
  static const std::vector<ParamField<P>> fields = {
      {"diameter_m", &P::diameter_m},
      {"min_depth_m", &P::min_depth_m},
      {"max_depth_m", &P::max_depth_m},
      {"depth_sigma_floor_m", &P::depth_sigma_floor_m},
      {"depth_sigma_per_m2", &P::depth_sigma_per_m2},
      {"depth_core_fraction", &P::depth_core_fraction},
      {"depth_min_valid_fraction", &P::depth_min_valid_fraction},
      {"depth_min_inside_fraction", &P::depth_min_inside_fraction},
      {"depth_refute_excess_fraction", &P::depth_refute_excess_fraction},
      {"outline_sigma_px", &P::outline_sigma_px},
      {"region_growth", &P::region_growth},
      {"min_outline_points", &P::min_outline_points},
      {"box_edge_sigma_px", &P::box_edge_sigma_px},
  };
  return fields;
}

}  // namespace

const std::vector<std::string>& PerceptionSectionNames() {
  static const std::vector<std::string> names = {"detector", "tracker", "box_filter", "localiser"};
  return names;
}

void ApplyPerceptionSection(const std::string& section_name, const nlohmann::json& section,
                            const std::string& source, BalloonPipelineParams& params) {
  BalloonPipelineParams changed = params;
  if (section_name == "detector") {
    ApplyParamSection(section, source, section_name, DetectorFields(), changed.detector);
  } else if (section_name == "tracker") {
    ApplyParamSection(section, source, section_name, TrackerFields(), changed.tracker);
  } else if (section_name == "box_filter") {
    ApplyParamSection(section, source, section_name, BoxFilterFields(), changed.tracker.kalman);
  } else if (section_name == "localiser") {
    ApplyParamSection(section, source, section_name, LocaliserFields(), changed.localiser);
  } else {
    throw std::invalid_argument(source + ": no perception section '" + section_name + "'");
  }
  try {
    changed.detector.Validate();
    changed.tracker.Validate();
    changed.tracker.kalman.Validate();
    changed.localiser.Validate();
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(source + ": " + section_name + ": " + error.what());
  }
  params = changed;
}

nlohmann::json PerceptionParamsJson(const BalloonPipelineParams& params) {
  return {{"detector", ParamSectionJson(DetectorFields(), params.detector)},
          {"tracker", ParamSectionJson(TrackerFields(), params.tracker)},
          {"box_filter", ParamSectionJson(BoxFilterFields(), params.tracker.kalman)},
          {"localiser", ParamSectionJson(LocaliserFields(), params.localiser)}};
}

std::vector<std::string> PerceptionParamKeys(const std::string& section_name) {
  if (section_name == "detector") return ParamKeys(DetectorFields());
  if (section_name == "tracker") return ParamKeys(TrackerFields());
  if (section_name == "box_filter") return ParamKeys(BoxFilterFields());
  if (section_name == "localiser") return ParamKeys(LocaliserFields());
  return {};
}

}  // namespace talon::tools
