#include <algorithm>
#include <numbers>

#include "sim/scenario_sections.hpp"

namespace talon::sim::detail {
namespace {

using tinyxml2::XMLElement;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kBig = 1e9;

void ReadMultirotor(const XmlReader& xml, const XMLElement& e, MultirotorParams& p) {
  xml.CheckAttributes(e, {"mass_kg", "ixx_kgm2", "iyy_kgm2", "izz_kgm2", "rotor_count",
                          "arm_length_m", "thrust_coefficient", "drag_torque_coefficient",
                          "max_rotor_speed_rad_s", "motor_time_constant_ms", "drag_coefficient",
                          "spike_length_m", "spike_x_m", "spike_z_m", "spike_tip_radius_m"});
  p.mass_kg = xml.Number(e, "mass_kg", p.mass_kg, 0.1, 100.0);
  p.inertia_kgm2 = {xml.Number(e, "ixx_kgm2", p.inertia_kgm2.x(), 1e-4, 100.0),
                    xml.Number(e, "iyy_kgm2", p.inertia_kgm2.y(), 1e-4, 100.0),
                    xml.Number(e, "izz_kgm2", p.inertia_kgm2.z(), 1e-4, 100.0)};
  p.rotor_count = xml.Integer(e, "rotor_count", p.rotor_count, 4, 8);
  p.arm_length_m = xml.Number(e, "arm_length_m", p.arm_length_m, 0.05, 5.0);
  p.thrust_coefficient_N_s2_per_rad2 =
      xml.Number(e, "thrust_coefficient", p.thrust_coefficient_N_s2_per_rad2, 1e-9, 1.0);
  p.drag_torque_coefficient_Nm_s2_per_rad2 = xml.Number(
      e, "drag_torque_coefficient", p.drag_torque_coefficient_Nm_s2_per_rad2, 1e-12, 1.0);
  p.max_rotor_speed_rad_s =
      xml.Number(e, "max_rotor_speed_rad_s", p.max_rotor_speed_rad_s, 10.0, 10000.0);
  p.motor_time_constant_s =
      1e-3 * xml.Number(e, "motor_time_constant_ms", 1e3 * p.motor_time_constant_s, 1.0, 1000.0);
  p.drag_coefficient = xml.Number(e, "drag_coefficient", p.drag_coefficient, 0.0, 10.0);
  p.spike_length_m = xml.Number(e, "spike_length_m", p.spike_length_m, 0.05, 5.0);
  p.spike_base_B.x() = xml.Number(e, "spike_x_m", p.spike_base_B.x(), -5.0, 5.0);
  p.spike_base_B.z() = xml.Number(e, "spike_z_m", p.spike_base_B.z(), -5.0, 5.0);
  p.spike_tip_radius_m = xml.Number(e, "spike_tip_radius_m", p.spike_tip_radius_m, 0.002, 0.2);
  if (p.MaxTotalThrust_N() < 1.2 * p.mass_kg * 9.81) {
    xml.Fail(e, "the rotors cannot lift the vehicle: max thrust " +
                    std::to_string(p.MaxTotalThrust_N()) + " N; expected at least 1.2 x weight (" +
                    std::to_string(1.2 * p.mass_kg * 9.81) + " N)");
  }
}

void ReadAutopilot(const XmlReader& xml, const XMLElement& e, AutopilotParams& p) {
  xml.CheckAttributes(
      e, {"max_tilt_deg", "max_horizontal_speed_m_s", "max_vertical_speed_m_s",
          "max_horizontal_accel_m_s2", "max_vertical_accel_m_s2", "max_yaw_rate_deg_s"});
  p.max_tilt_rad = kDeg * xml.Number(e, "max_tilt_deg", p.max_tilt_rad / kDeg, 1.0, 60.0);
  p.max_horizontal_speed_m_s =
      xml.Number(e, "max_horizontal_speed_m_s", p.max_horizontal_speed_m_s, 0.1, 30.0);
  p.max_vertical_speed_m_s =
      xml.Number(e, "max_vertical_speed_m_s", p.max_vertical_speed_m_s, 0.1, 10.0);
  p.max_horizontal_accel_m_s2 =
      xml.Number(e, "max_horizontal_accel_m_s2", p.max_horizontal_accel_m_s2, 0.1, 10.0);
  p.max_vertical_accel_m_s2 =
      xml.Number(e, "max_vertical_accel_m_s2", p.max_vertical_accel_m_s2, 0.1, 10.0);
  p.max_yaw_rate_rad_s =
      kDeg * xml.Number(e, "max_yaw_rate_deg_s", p.max_yaw_rate_rad_s / kDeg, 1.0, 360.0);
}

void ReadEstimator(const XmlReader& xml, const XMLElement& e, EstimatorParams& p) {
  xml.CheckAttributes(e, {"rate_hz",
                          "latency_ms",
                          "gnss_rate_hz",
                          "gnss_horizontal_noise_std_m",
                          "gnss_vertical_noise_std_m",
                          "gnss_bias_std_m",
                          "gnss_bias_random_walk_m_sqrt_s",
                          "velocity_noise_std_m_s",
                          "gnss_noise_scale",
                          "accel_noise_std_m_s2",
                          "accel_bias_std_m_s2",
                          "gyro_noise_std_rad_s",
                          "gyro_bias_std_rad_s",
                          "imu_bias_correlation_s",
                          "yaw_bias_std_deg",
                          "compass_noise_std_deg",
                          "tilt_gain_per_s",
                          "yaw_gain_per_s",
                          "accel_reference_time_constant_s",
                          "filter_accel_noise_std_m_s2",
                          "filter_vertical_accel_bias_std_m_s2",
                          "filter_vertical_accel_bias_walk_m_s2_sqrt_s"});
  p.rate_hz = xml.Number(e, "rate_hz", p.rate_hz, 1.0, 1000.0);
  p.latency_s = 1e-3 * xml.Number(e, "latency_ms", 1e3 * p.latency_s, 0.0, 500.0);
  p.gnss_noise_scale = xml.Number(e, "gnss_noise_scale", p.gnss_noise_scale, 0.0, 100.0);
  GnssParams& g = p.gnss;
  g.rate_hz = xml.Number(e, "gnss_rate_hz", g.rate_hz, 0.1, 100.0);
  g.horizontal_noise_std_m =
      xml.Number(e, "gnss_horizontal_noise_std_m", g.horizontal_noise_std_m, 0.0, 100.0);
  g.vertical_noise_std_m =
      xml.Number(e, "gnss_vertical_noise_std_m", g.vertical_noise_std_m, 0.0, 100.0);
  g.bias_std_m = xml.Number(e, "gnss_bias_std_m", g.bias_std_m, 0.0, 100.0);
  g.bias_random_walk_m_sqrt_s =
      xml.Number(e, "gnss_bias_random_walk_m_sqrt_s", g.bias_random_walk_m_sqrt_s, 0.0, 10.0);
  g.velocity_noise_std_m_s =
      xml.Number(e, "velocity_noise_std_m_s", g.velocity_noise_std_m_s, 0.0, 10.0);
  ImuParams& i = p.imu;
  i.accel_noise_std_m_s2 = xml.Number(e, "accel_noise_std_m_s2", i.accel_noise_std_m_s2, 0.0, 10.0);
  i.accel_bias_std_m_s2 = xml.Number(e, "accel_bias_std_m_s2", i.accel_bias_std_m_s2, 0.0, 2.0);
  i.gyro_noise_std_rad_s = xml.Number(e, "gyro_noise_std_rad_s", i.gyro_noise_std_rad_s, 0.0, 1.0);
  i.gyro_bias_std_rad_s = xml.Number(e, "gyro_bias_std_rad_s", i.gyro_bias_std_rad_s, 0.0, 0.1);
  i.bias_correlation_s = xml.Number(e, "imu_bias_correlation_s", i.bias_correlation_s, 1.0, 1e6);
  i.compass_bias_std_rad =
      kDeg * xml.Number(e, "yaw_bias_std_deg", i.compass_bias_std_rad / kDeg, 0.0, 90.0);
  i.compass_noise_std_rad =
      kDeg * xml.Number(e, "compass_noise_std_deg", i.compass_noise_std_rad / kDeg, 0.0, 90.0);
  NavigationFilterParams& f = p.filter;
  f.tilt_gain_per_s = xml.Number(e, "tilt_gain_per_s", f.tilt_gain_per_s, 0.0, 10.0);
  f.yaw_gain_per_s = xml.Number(e, "yaw_gain_per_s", f.yaw_gain_per_s, 0.0, 10.0);
  f.accel_reference_time_constant_s = xml.Number(e, "accel_reference_time_constant_s",
                                                 f.accel_reference_time_constant_s, 0.01, 10.0);
  f.accel_noise_std_m_s2 =
      xml.Number(e, "filter_accel_noise_std_m_s2", f.accel_noise_std_m_s2, 1e-4, 10.0);
  f.vertical_accel_bias_std_m_s2 = xml.Number(e, "filter_vertical_accel_bias_std_m_s2",
                                              f.vertical_accel_bias_std_m_s2, 1e-4, 10.0);
  f.vertical_accel_bias_walk_m_s2_sqrt_s =
      xml.Number(e, "filter_vertical_accel_bias_walk_m_s2_sqrt_s",
                 f.vertical_accel_bias_walk_m_s2_sqrt_s, 0.0, 1.0);
}

void ReadDepthCamera(const XmlReader& xml, const XMLElement& e,
                     const std::vector<CameraSpec>& cameras, DepthCameraSpec& d) {
  xml.CheckAttributes(
      e, {"enabled", "camera", "width_px", "height_px", "hfov_deg", "vfov_deg", "decimation",
          "rate_hz", "latency_ms", "min_depth_m", "max_depth_m", "baseline_m", "subpixel_px",
          "edge_fraction", "edge_min_m", "invalid_fraction", "net_coverage_min"});
  d.enabled = xml.Boolean(e, "enabled", d.enabled);
  std::vector<std::string> names;
  for (const CameraSpec& c : cameras)
    names.push_back(c.name);
  d.camera = xml.Text(e, "camera", d.camera);
  if (d.enabled && std::find(names.begin(), names.end(), d.camera) == names.end()) {
    xml.Fail(e, "depth_camera camera=\"" + d.camera +
                    "\" names no camera of this UAV; did you mean '" +
                    XmlReader::Nearest(d.camera, names) + "'?");
  }
  d.width_px = xml.Integer(e, "width_px", d.width_px, 8, 4096);
  d.height_px = xml.Integer(e, "height_px", d.height_px, 8, 4096);
  d.hfov_rad = kDeg * xml.Number(e, "hfov_deg", d.hfov_rad / kDeg, 5.0, 170.0);
  d.vfov_rad = kDeg * xml.Number(e, "vfov_deg", d.vfov_rad / kDeg, 5.0, 170.0);
  d.decimation = xml.Integer(e, "decimation", d.decimation, 1, 16);
  d.rate_hz = xml.Number(e, "rate_hz", d.rate_hz, 0.1, 1000.0);
  d.latency_s = 1e-3 * xml.Number(e, "latency_ms", 1e3 * d.latency_s, 0.0, 1000.0);
  d.min_depth_m = xml.Number(e, "min_depth_m", d.min_depth_m, 0.0, 100.0);
  d.max_depth_m = xml.Number(e, "max_depth_m", d.max_depth_m, d.min_depth_m, 1000.0);
  d.baseline_m = xml.Number(e, "baseline_m", d.baseline_m, 0.001, 10.0);
  d.subpixel_px = xml.Number(e, "subpixel_px", d.subpixel_px, 0.0, 10.0);
  d.edge_fraction = xml.Number(e, "edge_fraction", d.edge_fraction, 0.0, 10.0);
  d.edge_min_m = xml.Number(e, "edge_min_m", d.edge_min_m, 0.0, 100.0);
  d.invalid_fraction = xml.Number(e, "invalid_fraction", d.invalid_fraction, 0.0, 1.0);
  d.net_coverage_min = xml.Number(e, "net_coverage_min", d.net_coverage_min, 0.0, 1.0);
}

UavSpec ReadUav(const XmlReader& xml, const XMLElement& e, const ArenaSpec& arena) {
  xml.CheckChildren(e, {"multirotor", "autopilot", "estimator", "camera", "depth_camera"});
  UavSpec uav;
  uav.name = xml.Text(e, "name", "uav");
  uav.p_WB = {
      xml.Number(e, "x_m", arena.takeoff_min_W.x() + 0.5 * arena.takeoff_size_m.x(), -kBig, kBig),
      xml.Number(e, "y_m", arena.takeoff_min_W.y() + 0.5 * arena.takeoff_size_m.y(), -kBig, kBig),
      xml.Number(e, "z_m", uav.p_WB.z(), 0.0, arena.height_m)};
  uav.yaw_rad = kDeg * xml.Number(e, "yaw_deg", 0.0, -360.0, 360.0);
  if (const XMLElement* m = e.FirstChildElement("multirotor"))
    ReadMultirotor(xml, *m, uav.multirotor);
  if (const XMLElement* a = e.FirstChildElement("autopilot")) ReadAutopilot(xml, *a, uav.autopilot);
  if (const XMLElement* s = e.FirstChildElement("estimator")) ReadEstimator(xml, *s, uav.estimator);
  if (e.FirstChildElement("camera") != nullptr) uav.cameras.clear();
  for (const XMLElement* c = e.FirstChildElement("camera"); c != nullptr;
       c = c->NextSiblingElement("camera")) {
    CameraSpec camera = ReadCamera(xml, *c);
    for (const CameraSpec& other : uav.cameras) {
      if (other.name == camera.name) xml.Fail(*c, "a second camera named '" + camera.name + "'");
    }
    uav.cameras.push_back(camera);
  }
  if (const XMLElement* d = e.FirstChildElement("depth_camera")) {
    ReadDepthCamera(xml, *d, uav.cameras, uav.depth);
  } else if (std::none_of(uav.cameras.begin(), uav.cameras.end(),
                          [&](const CameraSpec& c) { return c.name == uav.depth.camera; })) {
    uav.depth.enabled = false;
  }
  return uav;
}

}  // namespace

void ReadUavs(const XmlReader& xml, const XMLElement& root, Scenario& scenario) {
  scenario.uavs.clear();
  for (const XMLElement* e = root.FirstChildElement("uav"); e != nullptr;
       e = e->NextSiblingElement("uav")) {
    xml.CheckAttributes(*e, {"name", "count", "spacing_m", "x_m", "y_m", "z_m", "yaw_deg"});
    const int count = xml.Integer(*e, "count", 1, 1, 100);
    const double spacing_m = xml.Number(*e, "spacing_m", 3.0, 1.6, 100.0);
    const UavSpec first = ReadUav(xml, *e, scenario.arena);
    for (int k = 0; k < count; ++k) {
      UavSpec uav = first;
      // A row of copies across the arena (along y), named name1, name2, ...
      uav.p_WB.y() += k * spacing_m;
      if (count > 1) uav.name += std::to_string(k + 1);
      const double half_box_m = 0.5 * uav.multirotor.collision_box_m.x();
      if (!scenario.arena.Contains(uav.p_WB.head<2>(), half_box_m)) {
        xml.Fail(*e, "UAV '" + uav.name + "' starts outside the arena (at least " +
                         std::to_string(half_box_m) + " m from the nets)");
      }
      for (const UavSpec& other : scenario.uavs) {
        if (other.name == uav.name) xml.Fail(*e, "a second UAV named '" + uav.name + "'");
      }
      scenario.uavs.push_back(uav);
    }
  }
  if (scenario.uavs.empty()) {
    xml.Fail(root, "the scenario has no <uav>; expected at least one");
  }
}

void ReadDistractor(const XmlReader& xml, const XMLElement& e, Scenario& scenario) {
  xml.CheckAttributes(e, {"shape", "x_m", "y_m", "z_m", "size_m", "height_m", "yaw_deg", "colour"});
  DistractorSpec d;
  const std::string shape =
      xml.Choice(e, "shape", "sphere", {"sphere", "box", "cylinder", "panel"});
  d.shape = shape == "box"        ? DistractorSpec::Shape::kBox
            : shape == "cylinder" ? DistractorSpec::Shape::kCylinder
            : shape == "panel"    ? DistractorSpec::Shape::kPanel
                                  : DistractorSpec::Shape::kSphere;
  d.size_m = xml.Number(e, "size_m", d.size_m, 0.01, 50.0);
  d.height_m = xml.Number(e, "height_m", d.size_m, 0.01, 50.0);
  if (d.shape == DistractorSpec::Shape::kSphere && e.Attribute("height_m") != nullptr) {
    xml.Fail(e, "a sphere has no height_m; expected size_m (its diameter) only");
  }
  d.yaw_rad = kDeg * xml.Number(e, "yaw_deg", 0.0, -360.0, 360.0);
  d.p_W = {xml.Number(e, "x_m", 0.0, -kBig, kBig), xml.Number(e, "y_m", 0.0, -kBig, kBig),
           xml.Number(e, "z_m", 0.5 * d.Height_m(), -kBig, kBig)};
  d.colour = xml.ColourValue(e, "colour", d.colour);
  scenario.distractors.push_back(d);
}

void ReadFaults(const XmlReader& xml, const XMLElement& e, Scenario& scenario) {
  xml.CheckAttributes(e, {});
  xml.CheckChildren(e, {"camera_dropout", "uav_failure", "gnss_noise", "spike_miss"});
  std::vector<std::string> names;
  for (const UavSpec& uav : scenario.uavs)
    names.push_back(uav.name);
  auto uav_index = [&](const XMLElement& f) {
    const std::string name = xml.Text(f, "uav", names.front());
    const auto found = std::find(names.begin(), names.end(), name);
    if (found == names.end()) {
      xml.Fail(f, "uav=\"" + name + "\" names no UAV; did you mean '" +
                      XmlReader::Nearest(name, names) + "'?");
    }
    return static_cast<int>(found - names.begin());
  };
  for (const XMLElement* f = e.FirstChildElement(); f != nullptr; f = f->NextSiblingElement()) {
    const std::string_view kind = f->Name();
    if (kind == "camera_dropout") {
      xml.CheckAttributes(*f, {"uav", "camera", "start_s", "duration_s"});
      scenario.faults.camera_dropouts.push_back({uav_index(*f), xml.Text(*f, "camera", "forward"),
                                                 xml.Number(*f, "start_s", 0, 0, kBig),
                                                 xml.Number(*f, "duration_s", 1, 0, kBig)});
    } else if (kind == "uav_failure") {
      xml.CheckAttributes(*f, {"uav", "time_s"});
      scenario.faults.uav_failures.push_back({uav_index(*f), xml.Number(*f, "time_s", 0, 0, kBig)});
    } else if (kind == "spike_miss") {
      xml.CheckAttributes(*f, {"uav", "count", "blunt_s"});
      scenario.faults.spike_misses.push_back({uav_index(*f), xml.Integer(*f, "count", 1, 1, 1000),
                                              xml.FixedNumber(*f, "blunt_s", 2.0, 0.0, 60.0)});
    } else {
      xml.CheckAttributes(*f, {"uav", "start_s", "scale"});
      scenario.faults.gnss_degradations.push_back({uav_index(*f),
                                                   xml.Number(*f, "start_s", 0, 0, kBig),
                                                   xml.Number(*f, "scale", 1, 0, 100)});
    }
  }
}

}  // namespace talon::sim::detail
