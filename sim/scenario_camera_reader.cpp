#include <cmath>
#include <numbers>
#include <string>

#include "sim/scenario_sections.hpp"

namespace talon::sim::detail {
namespace {

using tinyxml2::XMLElement;

constexpr double kDeg = std::numbers::pi / 180.0;

// The lens must map the image one to one: r_d = r (1 + k1 r^2 + k2 r^4 + k3 r^6) must keep
// growing out to well beyond the image's corner, or the calibration cannot be inverted.
void CheckDistortion(const XmlReader& xml, const XMLElement& e, const CameraSpec& c) {
  const double fx = 0.5 * c.width_px / std::tan(0.5 * c.hfov_rad);
  const double corner = std::hypot(0.5 * c.width_px, 0.5 * c.height_px) / fx;
  const perception::RadialTangentialDistortion& d = c.distortion;
  for (double r = 0.0; r <= 1.5 * corner; r += 0.01 * corner) {
    const double r2 = r * r;
    const double slope = 1.0 + r2 * (3.0 * d.k1 + r2 * (5.0 * d.k2 + r2 * 7.0 * d.k3));
    if (slope <= 0.0) {
      xml.Fail(e, "the lens distortion (k1, k2, k3) folds over at " + std::to_string(r / corner) +
                      " of the corner's radius; expected a distortion that stays one to one out "
                      "to 1.5 times the corner");
    }
  }
}

void ReadLens(const XmlReader& xml, const XMLElement& e, CameraSpec& c) {
  perception::RadialTangentialDistortion& d = c.distortion;
  d.k1 = xml.Number(e, "k1", d.k1, -1.0, 1.0);
  d.k2 = xml.Number(e, "k2", d.k2, -1.0, 1.0);
  d.k3 = xml.Number(e, "k3", d.k3, -1.0, 1.0);
  d.p1 = xml.Number(e, "p1", d.p1, -0.05, 0.05);
  d.p2 = xml.Number(e, "p2", d.p2, -0.05, 0.05);
  CheckDistortion(xml, e, c);
}

void ReadSensor(const XmlReader& xml, const XMLElement& e, CameraSpec& c) {
  c.read_noise_std = xml.Number(e, "read_noise_std", c.read_noise_std, 0.0, 50.0);
  c.electrons_per_level = xml.Number(e, "electrons_per_level", c.electrons_per_level, 0.0, 1e6);
  c.motion_blur = xml.Boolean(e, "motion_blur", c.motion_blur);
  c.blur_depth_m = xml.Number(e, "blur_depth_m", c.blur_depth_m, 0.1, 1e4);
  // No exposure outlasts the frame it belongs to.
  const double frame_ms = 1e3 / c.rate_hz;
  c.reference_exposure_s =
      1e-3 * xml.Number(e, "reference_exposure_ms", 1e3 * c.reference_exposure_s, 0.001, 1000.0);
  c.auto_exposure = xml.Boolean(e, "auto_exposure", c.auto_exposure);
  c.exposure_min_s =
      1e-3 * xml.Number(e, "exposure_min_ms", 1e3 * c.exposure_min_s, 0.001, frame_ms);
  c.exposure_max_s =
      1e-3 * xml.Number(e, "exposure_max_ms", std::min(1e3 * c.exposure_max_s, frame_ms),
                        1e3 * c.exposure_min_s, frame_ms);
  c.exposure_s = 1e-3 * xml.Number(e, "exposure_ms", 1e3 * c.exposure_s, 0.001, frame_ms);
  c.exposure_target = xml.Number(e, "exposure_target", c.exposure_target, 1.0, 254.0);
  c.exposure_time_constant_s =
      xml.Number(e, "exposure_time_constant_s", c.exposure_time_constant_s, 0.001, 100.0);
  c.gain_max = xml.Number(e, "gain_max", c.gain_max, 1.0, 1000.0);
  c.latency_s = 1e-3 * xml.Number(e, "latency_ms", 1e3 * c.latency_s, 0.0, 10000.0);
  c.drop_probability = xml.Number(e, "drop_probability", c.drop_probability, 0.0, 0.99);
}

}  // namespace

CameraSpec ReadCamera(const XmlReader& xml, const XMLElement& e) {
  xml.CheckAttributes(e, {"name",
                          "width_px",
                          "height_px",
                          "hfov_deg",
                          "rate_hz",
                          "x_m",
                          "y_m",
                          "z_m",
                          "pitch_down_deg",
                          "stabilised",
                          "k1",
                          "k2",
                          "k3",
                          "p1",
                          "p2",
                          "read_noise_std",
                          "electrons_per_level",
                          "motion_blur",
                          "blur_depth_m",
                          "reference_exposure_ms",
                          "auto_exposure",
                          "exposure_ms",
                          "exposure_min_ms",
                          "exposure_max_ms",
                          "exposure_target",
                          "exposure_time_constant_s",
                          "gain_max",
                          "latency_ms",
                          "drop_probability"});
  const std::string name = xml.Text(e, "name", "forward");
  CameraSpec c = name == "manipulator" ? CameraSpec::Manipulator() : CameraSpec::Forward();
  c.name = name;
  c.width_px = xml.Integer(e, "width_px", c.width_px, 16, 8192);
  c.height_px = xml.Integer(e, "height_px", c.height_px, 16, 8192);
  c.hfov_rad = kDeg * xml.Number(e, "hfov_deg", c.hfov_rad / kDeg, 5.0, 170.0);
  c.rate_hz = xml.Number(e, "rate_hz", c.rate_hz, 0.1, 1000.0);
  c.p_BC = {xml.Number(e, "x_m", c.p_BC.x(), -5.0, 5.0),
            xml.Number(e, "y_m", c.p_BC.y(), -5.0, 5.0),
            xml.Number(e, "z_m", c.p_BC.z(), -5.0, 5.0)};
  c.pitch_down_rad = kDeg * xml.Number(e, "pitch_down_deg", c.pitch_down_rad / kDeg, -90.0, 90.0);
  c.stabilised = xml.Boolean(e, "stabilised", c.stabilised);
  ReadLens(xml, e, c);
  ReadSensor(xml, e, c);
  return c;
}

}  // namespace talon::sim::detail
