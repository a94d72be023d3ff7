#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "sim/colour.hpp"

namespace talon::sim {

/// The true state of the whole world at one instant, for traces and scoring (never for the
/// mission, which sees only estimates and pixels).
struct GroundTruth {
  struct Uav {
    std::string name;
    Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
    Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();
    Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
    bool crashed = false;
    bool motors_off = false;
  };
  struct Balloon {
    int id = 0;
    Eigen::Vector3d p_WT = Eigen::Vector3d::Zero();
    double diameter_m = 0.0;
    Colour colour;
    bool popped = false;
  };

  double time_s = 0.0;
  Eigen::Vector3d v_wind_W = Eigen::Vector3d::Zero();
  std::vector<Uav> uavs;
  std::vector<Balloon> balloons;
};

}  // namespace talon::sim
