#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "control/frames/frame.hpp"

namespace talon::control {

/// The rotation that re-expresses a vector given in frame From in frame To: v_To = R * v_From.
/// Named as Drake does: `Rotation<World, Body> R_WB`. Composition cancels visibly and is
/// checked by the compiler: `R_WC = R_WB * R_BC` compiles, `R_WB * R_WC` does not.
template <class To, class From>
class Rotation {
 public:
  /// Identity.
  Rotation() = default;

  /// From a proper rotation matrix (orthonormal, det +1); the caller guarantees it.
  explicit Rotation(const Eigen::Matrix3d& matrix) : matrix_(matrix) {}

  /// From a unit quaternion, as an autopilot reports attitude.
  explicit Rotation(const Eigen::Quaterniond& q) : matrix_(q.normalized().toRotationMatrix()) {}

  const Eigen::Matrix3d& matrix() const { return matrix_; }

  /// R_FromTo = R_ToFrom^T.
  Rotation<From, To> Inverse() const { return Rotation<From, To>(matrix_.transpose()); }

  /// v_To = R_ToFrom * v_From.
  FrameVector<To> operator*(const FrameVector<From>& v_From) const {
    return FrameVector<To>(matrix_ * v_From.v);
  }

  /// R_ToOther = R_ToFrom * R_FromOther.
  template <class Other>
  Rotation<To, Other> operator*(const Rotation<From, Other>& other) const {
    return Rotation<To, Other>(matrix_ * other.matrix());
  }

 private:
  Eigen::Matrix3d matrix_ = Eigen::Matrix3d::Identity();
};

}  // namespace talon::control
