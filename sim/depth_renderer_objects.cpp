// DepthRenderer's objects: each becomes a primitive in the camera frame with the rectangle
// of pixels it may cover, and only those pixels' rays test it.
#include <algorithm>

#include "sim/depth_renderer.hpp"

namespace talon::sim {
namespace {

constexpr double kPostRadius_m = 0.05;

}  // namespace

void DepthRenderer::AddSphere(const Eigen::Vector3d& c_C, double radius_m) {
  Primitive p;
  p.kind = Primitive::Kind::kSphere;
  p.a_C = c_C;
  p.radius_m = radius_m;
  p.rect = SphereImageRect(c_C, radius_m, camera_.intrinsics());
  if (!p.rect.empty()) primitives_.push_back(p);
}

void DepthRenderer::AddCapsule(const Eigen::Vector3d& a_C, const Eigen::Vector3d& b_C,
                               double radius_m) {
  Primitive p;
  p.kind = Primitive::Kind::kCapsule;
  p.a_C = a_C;
  p.b_C = b_C;
  p.radius_m = radius_m;
  p.rect = CapsuleImageRect(a_C, b_C, radius_m, camera_.intrinsics());
  if (!p.rect.empty()) primitives_.push_back(p);
}

void DepthRenderer::AddBox(const Eigen::Isometry3d& X_CD, const Eigen::Vector3d& size_m) {
  Primitive p;
  p.kind = Primitive::Kind::kBox;
  p.X_DC = X_CD.inverse();
  p.half_m = 0.5 * size_m;
  // Culled by the box's circumscribed ball.
  p.rect = SphereImageRect(X_CD.translation(), p.half_m.norm(), camera_.intrinsics());
  if (!p.rect.empty()) primitives_.push_back(p);
}

void DepthRenderer::CollectPrimitives(const Eigen::Isometry3d& X_CW, const SceneView& scene,
                                      int skip_uav_index) {
  primitives_.clear();
  for (const SceneView::Balloon& balloon : scene.balloons) {
    AddCapsule(X_CW * balloon.p_W_base, X_CW * balloon.p_W_pole_top, balloon.pole_radius_m);
    if (!balloon.popped) AddSphere(X_CW * balloon.p_WT, balloon.radius_m);
  }
  for (const Eigen::Vector3d& foot_W : net_posts_W_) {
    AddCapsule(X_CW * foot_W, X_CW * (foot_W + Eigen::Vector3d(0, 0, arena_.height_m)),
               kPostRadius_m);
  }
  for (const DistractorSpec& d : scene.distractors) {
    if (d.shape == DistractorSpec::Shape::kSphere) {
      AddSphere(X_CW * d.p_W, 0.5 * d.size_m);
    } else {
      Eigen::Isometry3d X_WD = Eigen::Isometry3d::Identity();
      X_WD.translation() = d.p_W;
      AddBox(X_CW * X_WD, Eigen::Vector3d::Constant(d.size_m));
    }
  }
  for (std::size_t i = 0; i < scene.uavs.size(); ++i) {
    if (static_cast<int>(i) == skip_uav_index) continue;
    AddBox(X_CW * scene.uavs[i].X_WB, scene.uavs[i].box_m);
  }
}

void DepthRenderer::CastPrimitives() {
  const int width = static_cast<int>(x_n_.size());
  for (const Primitive& p : primitives_) {
    for (int v = p.rect.v0; v <= p.rect.v1; ++v) {
      float* row = &ideal_m_[static_cast<std::size_t>(v) * width];
      for (int u = p.rect.u0; u <= p.rect.u1; ++u) {
        const Eigen::Vector3d d_C(x_n_[u], y_n_[v], 1.0);
        double z = 0.0;
        switch (p.kind) {
          case Primitive::Kind::kSphere:
            z = RaySphereDepth(d_C, p.a_C, p.radius_m);
            break;
          case Primitive::Kind::kCapsule:
            z = RayCapsuleDepth(d_C, p.a_C, p.b_C, p.radius_m);
            break;
          case Primitive::Kind::kBox:
            z = RayBoxDepth(d_C, p.X_DC, p.half_m);
            break;
        }
        row[u] = std::min(row[u], static_cast<float>(z));
      }
    }
  }
}

}  // namespace talon::sim
