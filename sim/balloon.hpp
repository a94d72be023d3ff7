#pragma once

#include <ode/ode.h>

#include <Eigen/Core>

#include "sim/balloon_spec.hpp"

namespace talon::sim {

/// A balloon on a flexible pole: one ODE rigid body (pole and sphere) on a universal joint
/// at the pole's foot. The joint's stops, set at zero with lo == hi, act on both axes as a
/// spring and damper: ODE's stop ERP and CFM at step h give stiffness k and damping c when
///   ERP = h k / (h k + c),  CFM = 1 / (h k + c),
/// with c reduced by k h to cancel the implicit spring's numerical damping (see the .cpp;
/// a damping below k h cannot be realised and becomes k h).
/// Gravity is applied by this class at the pole's and the sphere's own centres (ODE's
/// gravity is off for the body) so a popped balloon keeps an honest gravity torque.
/// Wind drag on the sphere and the pole makes it sway.
class Balloon {
 public:
  Balloon(dWorldID world, const BalloonSpec& spec, double step_s);
  ~Balloon();
  Balloon(const Balloon&) = delete;
  Balloon& operator=(const Balloon&) = delete;

  /// Stage "forces": gravity and wind drag for the coming dWorldStep.
  void ApplyForces(const Eigen::Vector3d& v_wind_W, double air_density_kgpm3);
  /// Removes the sphere: it no longer collides, is drawn, or weighs on the pole.
  void Pop();

  bool popped() const { return popped_; }
  const BalloonSpec& spec() const { return spec_; }
  /// Centre of the balloon (T, the target).
  Eigen::Vector3d p_WT() const;
  Eigen::Vector3d v_WT() const;
  /// Top of the pole, where the balloon is tied.
  Eigen::Vector3d p_W_pole_top() const;
  Eigen::Vector3d p_W_base() const;
  /// Sway of the pole from vertical about the joint's first (world x) and second axis.
  double SwayAngle1_rad() const;
  double SwayAngle2_rad() const;

  dBodyID body() const { return body_; }
  dGeomID sphere() const { return sphere_; }
  dGeomID pole() const { return pole_; }

 private:
  Eigen::Vector3d PointOnPole_W(double height_along_pole_m) const;

  BalloonSpec spec_;
  dBodyID body_ = nullptr;
  dJointID joint_ = nullptr;
  dGeomID sphere_ = nullptr;
  dGeomID pole_ = nullptr;
  /// Height of the body's origin (its centre of mass before a pop) along the pole.
  double origin_height_m_ = 0.0;
  bool popped_ = false;
};

}  // namespace talon::sim
