#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "sim/arena_spec.hpp"
#include "sim/colour.hpp"
#include "sim/distractor_spec.hpp"
#include "sim/lighting_spec.hpp"

namespace talon::sim {

/// What a camera can see at one instant, taken from the true world: the renderer draws
/// from this and nothing else, so it never touches ODE.
struct SceneView {
  struct Balloon {
    Eigen::Vector3d p_WT = Eigen::Vector3d::Zero();
    double radius_m = 0.0;
    Colour colour;
    bool popped = false;
    Eigen::Vector3d p_W_base = Eigen::Vector3d::Zero();
    Eigen::Vector3d p_W_pole_top = Eigen::Vector3d::Zero();
    double pole_radius_m = 0.01;
  };
  struct Uav {
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    Eigen::Vector3d box_m = Eigen::Vector3d::Zero();
  };

  ArenaSpec arena;
  std::vector<Balloon> balloons;
  std::vector<Uav> uavs;
  std::vector<DistractorSpec> distractors;
  LightingSpec lighting;
};

}  // namespace talon::sim
