#include "sim/balloon.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/check.hpp"

namespace talon::sim {
namespace {

constexpr double kGravity_m_s2 = 9.81;
constexpr double kPoleDragCoefficient = 1.2;

Eigen::Vector3d ToEigen(const dReal* v) {
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

}  // namespace

Balloon::Balloon(dWorldID world, const BalloonSpec& spec, double step_s) : spec_(spec) {
  TALON_SIM_CHECK(step_s > 0.0 && spec.diameter_m > 0.0 && spec.pole_length_m() > 0.0);
  const double L = spec.pole_length_m();
  const double r = spec.radius_m();
  dMass pole_mass;
  dMassSetCylinderTotal(&pole_mass, spec.pole_mass_kg, 3, spec.pole_radius_m, L);
  dMassTranslate(&pole_mass, 0, 0, 0.5 * L);
  dMass sphere_mass;
  dMassSetSphereTotal(&sphere_mass, spec.balloon_mass_kg, r);
  dMassTranslate(&sphere_mass, 0, 0, L + r);
  dMassAdd(&pole_mass, &sphere_mass);
  // ODE wants the centre of mass at the body's origin.
  origin_height_m_ = pole_mass.c[2];
  dMassTranslate(&pole_mass, 0, 0, -origin_height_m_);

  body_ = dBodyCreate(world);
  dBodySetMass(body_, &pole_mass);
  dBodySetGravityMode(body_, 0);
  dBodySetPosition(body_, spec.p_W_base.x(), spec.p_W_base.y(), origin_height_m_);

  sphere_ = dCreateSphere(nullptr, r);
  dGeomSetBody(sphere_, body_);
  dGeomSetOffsetPosition(sphere_, 0, 0, L + r - origin_height_m_);
  pole_ = dCreateCapsule(nullptr, spec.pole_radius_m, L);
  dGeomSetBody(pole_, body_);
  dGeomSetOffsetPosition(pole_, 0, 0, 0.5 * L - origin_height_m_);

  joint_ = dJointCreateUniversal(world, nullptr);
  dJointAttach(joint_, body_, nullptr);
  dJointSetUniversalAnchor(joint_, spec.p_W_base.x(), spec.p_W_base.y(), 0.0);
  dJointSetUniversalAxis1(joint_, 1, 0, 0);
  dJointSetUniversalAxis2(joint_, 0, 1, 0);
  // The stop's spring acts on the angle at the end of the step (implicit), which damps like
  // an extra k h of damping; take it off the damper so the realised damping is the spec's
  // (to first order in h; the sway frequency then matches its closed form within 0.04 % at
  // h = 4 ms, see tests/sim/balloon_test.cpp).
  const double hk = step_s * spec.stiffness_Nm_per_rad;
  const double damping = std::max(0.0, spec.damping_Nms_per_rad - hk);
  const double erp = hk / (hk + damping);
  const double cfm = 1.0 / (hk + damping);
  for (const int axis_offset : {0, static_cast<int>(dParamGroup)}) {
    dJointSetUniversalParam(joint_, dParamLoStop + axis_offset, 0.0);
    dJointSetUniversalParam(joint_, dParamHiStop + axis_offset, 0.0);
    dJointSetUniversalParam(joint_, dParamStopERP + axis_offset, erp);
    dJointSetUniversalParam(joint_, dParamStopCFM + axis_offset, cfm);
  }
}

Balloon::~Balloon() {
  dGeomDestroy(pole_);
  dGeomDestroy(sphere_);
}

Eigen::Vector3d Balloon::PointOnPole_W(double height_along_pole_m) const {
  dVector3 p;
  dBodyGetRelPointPos(body_, 0, 0, height_along_pole_m - origin_height_m_, p);
  return ToEigen(p);
}

Eigen::Vector3d Balloon::p_WT() const {
  return PointOnPole_W(spec_.height_m);
}

Eigen::Vector3d Balloon::v_WT() const {
  dVector3 v;
  dBodyGetRelPointVel(body_, 0, 0, spec_.height_m - origin_height_m_, v);
  return ToEigen(v);
}

Eigen::Vector3d Balloon::p_W_pole_top() const {
  return PointOnPole_W(spec_.pole_length_m());
}

Eigen::Vector3d Balloon::p_W_base() const {
  return Eigen::Vector3d(spec_.p_W_base.x(), spec_.p_W_base.y(), 0.0);
}

double Balloon::SwayAngle1_rad() const {
  return dJointGetUniversalAngle1(joint_);
}
double Balloon::SwayAngle2_rad() const {
  return dJointGetUniversalAngle2(joint_);
}

void Balloon::ApplyForces(const Eigen::Vector3d& v_wind_W, double air_density_kgpm3) {
  const double L = spec_.pole_length_m();
  const Eigen::Vector3d p_pole_W = PointOnPole_W(0.5 * L);
  dBodyAddForceAtPos(body_, 0, 0, -spec_.pole_mass_kg * kGravity_m_s2, p_pole_W.x(), p_pole_W.y(),
                     p_pole_W.z());
  dVector3 v;
  dBodyGetRelPointVel(body_, 0, 0, 0.5 * L - origin_height_m_, v);
  const Eigen::Vector3d v_air_pole = v_wind_W - ToEigen(v);
  const Eigen::Vector3d f_pole = 0.5 * air_density_kgpm3 * kPoleDragCoefficient * L * 2.0 *
                                 spec_.pole_radius_m * v_air_pole.norm() * v_air_pole;
  dBodyAddForceAtPos(body_, f_pole.x(), f_pole.y(), f_pole.z(), p_pole_W.x(), p_pole_W.y(),
                     p_pole_W.z());
  if (popped_) return;

  const Eigen::Vector3d p_T = p_WT();
  const double area_m2 = std::numbers::pi * spec_.radius_m() * spec_.radius_m();
  const Eigen::Vector3d v_air = v_wind_W - v_WT();
  const Eigen::Vector3d f_W =
      0.5 * air_density_kgpm3 * spec_.drag_coefficient * area_m2 * v_air.norm() * v_air -
      Eigen::Vector3d(0, 0, spec_.balloon_mass_kg * kGravity_m_s2);
  dBodyAddForceAtPos(body_, f_W.x(), f_W.y(), f_W.z(), p_T.x(), p_T.y(), p_T.z());
}

void Balloon::Pop() {
  if (popped_) return;
  popped_ = true;
  dGeomDisable(sphere_);
  // Keep the body's origin (and so the joint's anchors and zero angles) where it is and give
  // it the pole's mass with the pole's inertia about the foot: I about the origin is
  // I_foot - m d^2, d the origin's height. Gravity is ours, applied at the pole's centre.
  const double L = spec_.pole_length_m();
  const double m = spec_.pole_mass_kg;
  const double rp = spec_.pole_radius_m;
  const double I_foot = m * (3.0 * rp * rp + L * L) / 12.0 + m * 0.25 * L * L;
  const double I_origin = std::max(I_foot - m * origin_height_m_ * origin_height_m_, 0.05 * I_foot);
  dMass mass;
  dMassSetParameters(&mass, m, 0, 0, 0, I_origin, I_origin, 0.5 * m * rp * rp, 0, 0, 0);
  dBodySetMass(body_, &mass);
}

}  // namespace talon::sim
