#pragma once

#include <Eigen/Core>

namespace talon::control {

/// Frame tags. World is ENU (x east, y north, z up); Body is x forward, y left, z up;
/// Camera is x right, y down, z forward (the optical axis). They carry no data: they make
/// `Rotation<World, Body>` and `FrameVector<Camera>` distinct types, so a frame mix-up
/// (applying R_WB to a camera-frame vector) does not compile.
struct World {};
struct Body {};
struct Camera {};

/// A 3-vector expressed in frame F. `FrameVector<Camera> o_C` reads as what it is.
template <class F>
struct FrameVector {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();

  FrameVector() = default;
  explicit FrameVector(const Eigen::Vector3d& value) : v(value) {}
  FrameVector(double x, double y, double z) : v(x, y, z) {}

  FrameVector operator+(const FrameVector& other) const { return FrameVector(v + other.v); }
  FrameVector operator-(const FrameVector& other) const { return FrameVector(v - other.v); }
  FrameVector operator*(double scale) const { return FrameVector(v * scale); }
};

}  // namespace talon::control
