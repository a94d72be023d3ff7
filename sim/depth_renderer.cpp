#include "sim/depth_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/check.hpp"

namespace talon::sim {
namespace {

constexpr float kNoSurface = std::numeric_limits<float>::infinity();
constexpr int kQuantileBits = 16;

// Phi^-1((i + 0.5) / n) for i < n = 2^16, by Newton's method on Phi(x) = erfc(-x / sqrt 2) / 2
// from the middle outwards (each entry starts from its neighbour). A uniform 16-bit index
// into it is a normal draw whose variance falls short of 1 by less than 1e-3 (tails past 4.3
// sigma are cut), at the price of one table read instead of a Box-Muller pair.
const std::vector<float>& NormalQuantiles() {
  static const std::vector<float> table = [] {
    const int n = 1 << kQuantileBits;
    std::vector<float> q(n);
    double x = 0.0;
    for (int i = n / 2; i < n; ++i) {
      const double p = (i + 0.5) / n;
      for (int iteration = 0; iteration < 6; ++iteration) {
        const double cdf = 0.5 * std::erfc(-x / std::sqrt(2.0));
        const double pdf = std::exp(-0.5 * x * x) / std::sqrt(2.0 * 3.141592653589793);
        x -= (cdf - p) / pdf;
      }
      q[i] = static_cast<float>(x);
      q[n - 1 - i] = static_cast<float>(-x);
    }
    return q;
  }();
  return table;
}

}  // namespace

DepthRenderer::DepthRenderer(const DepthCameraSpec& spec, const ArenaSpec& arena,
                             std::mt19937_64 noise)
    : spec_(spec), arena_(arena), camera_(spec.Intrinsics()), noise_(std::move(noise)) {
  const perception::CameraIntrinsics& k = camera_.intrinsics();
  for (int u = 0; u < k.width_px; ++u)
    x_n_.push_back((u - k.cx_px) / k.fx_px);
  for (int v = 0; v < k.height_px; ++v)
    y_n_.push_back((v - k.cy_px) / k.fy_px);
  ideal_m_.assign(static_cast<std::size_t>(k.width_px) * k.height_px, kNoSurface);
  noise_per_m2_ = spec.NoiseStd_m(1.0);
  // Where a net can be opaque at all. A pixel's footprint on a plane holds the image of its
  // cross-section, a square of side r * (angular size) >= r cos^2(theta) / f at range r,
  // theta its angle off the axis, at most the image corner's; so both of the footprint's
  // spans are at least s = r cos^2(theta_max) / max(fx, fy), and its coverage at most
  // 1 - (1 - cord / mesh - cord / s)^2 (see NetDepth), below net_coverage_min beyond
  // s* = cord / (1 - cord / mesh - sqrt(1 - net_coverage_min)).
  const double x_max = (0.5 * k.width_px) / k.fx_px;
  const double y_max = (0.5 * k.height_px) / k.fy_px;
  const double cos2_max = 1.0 / (1.0 + x_max * x_max + y_max * y_max);
  const double open =
      1.0 - arena.net_cord_m / arena.net_mesh_m - std::sqrt(1.0 - spec.net_coverage_min);
  net_opaque_range_m_ = open <= 0.0
                            ? std::numeric_limits<double>::infinity()
                            : arena.net_cord_m / open * std::max(k.fx_px, k.fy_px) / cos2_max;
  // The nets' posts, where the colour camera draws them: about every 10 m along each side.
  const double L = arena.length_m;
  const double W = arena.width_m;
  const Eigen::Vector3d corners[4] = {{0, 0, 0}, {L, 0, 0}, {L, W, 0}, {0, W, 0}};
  for (int side = 0; side < 4; ++side) {
    const Eigen::Vector3d& a = corners[side];
    const Eigen::Vector3d& b = corners[(side + 1) % 4];
    const int posts = std::max(1, static_cast<int>(std::lround((b - a).norm() / 10.0)));
    for (int i = 0; i < posts; ++i)
      net_posts_W_.push_back(a + (b - a) * (static_cast<double>(i) / posts));
  }
  NormalQuantiles();
}

void DepthRenderer::Render(const Eigen::Isometry3d& X_WC, const SceneView& scene,
                           int skip_uav_index, cv::Mat& depth_m) {
  CastGroundAndNets(X_WC);
  CollectPrimitives(X_WC.inverse(), scene, skip_uav_index);
  CastPrimitives();
  Measure(depth_m);
}

void DepthRenderer::CastGroundAndNets(const Eigen::Isometry3d& X_WC) {
  const Eigen::Matrix3d& R_WC = X_WC.linear();
  const Eigen::Vector3d p_WC = X_WC.translation();
  const int width = static_cast<int>(x_n_.size());
  // One pixel's step across and down, in W: what a pixel's footprint on a net is made of.
  const Eigen::Vector3d step_u_W = R_WC.col(0) / camera_.intrinsics().fx_px;
  const Eigen::Vector3d step_v_W = R_WC.col(1) / camera_.intrinsics().fy_px;
  for (int net = 0; net < 4; ++net)
    net_near_[net] = std::abs(NetPlane_m(net) - p_WC[net / 2]) <= net_opaque_range_m_;
  for (std::size_t v = 0; v < y_n_.size(); ++v) {
    const Eigen::Vector3d row_W = R_WC.col(1) * y_n_[v] + R_WC.col(2);
    float* out = &ideal_m_[v * width];
    for (int u = 0; u < width; ++u) {
      const Eigen::Vector3d d_W = row_W + R_WC.col(0) * x_n_[u];
      float z = kNoSurface;
      if (d_W.z() < 0.0 && p_WC.z() > 0.0) z = static_cast<float>(-p_WC.z() / d_W.z());
      out[u] = z;
    }
    // A pixel sees the nearest of the ground and the opaque nets, whatever the order they are
    // cast in: net by net, each over the columns that can meet it within its opaque range.
    for (int net = 0; net < 4; ++net) {
      if (!net_near_[net]) continue;
      const auto [u0, u1] =
          cull_nets_ ? ColumnsInNetRange(net, p_WC, R_WC, row_W) : std::pair<int, int>{0, width};
      for (int u = u0; u < u1; ++u) {
        const Eigen::Vector3d d_W = row_W + R_WC.col(0) * x_n_[u];
        out[u] = NetDepth(net, p_WC, d_W, step_u_W, step_v_W, out[u]);
      }
    }
  }
}

double DepthRenderer::NetPlane_m(int net) const {
  // The planes x = 0, x = L (the mesh runs along y) and y = 0, y = W (along x).
  const double planes_m[4] = {0.0, arena_.length_m, 0.0, arena_.width_m};
  return planes_m[net];
}

std::pair<int, int> DepthRenderer::ColumnsInNetRange(int net, const Eigen::Vector3d& p_WC,
                                                     const Eigen::Matrix3d& R_WC,
                                                     const Eigen::Vector3d& row_W) const {
  // A ray d_W = row_W + x_n[u] R_WC.col(0) meets the net's plane at depth z = delta / d_n,
  // which NetDepth counts only for 0 < z <= range: s d_n >= |delta| / range with s the sign of
  // delta. s d_n = a + k x_n[u] is linear in x_n, which rises with u, so the columns are one
  // side of a threshold; two columns of margin keep every pixel NetDepth would take.
  const int width = static_cast<int>(x_n_.size());
  const int normal = net / 2;
  const double delta_m = NetPlane_m(net) - p_WC[normal];
  if (delta_m == 0.0) return {0, 0};
  const double s = delta_m > 0.0 ? 1.0 : -1.0;
  const double least = std::abs(delta_m) / net_opaque_range_m_;
  const double a = s * row_W[normal];
  const double k = s * R_WC(normal, 0);
  if (k == 0.0) return a >= 0.5 * least ? std::pair<int, int>{0, width} : std::pair<int, int>{0, 0};
  const perception::CameraIntrinsics& intrinsics = camera_.intrinsics();
  const double u_threshold = std::clamp(intrinsics.cx_px + intrinsics.fx_px * (least - a) / k, -4.0,
                                        static_cast<double>(width) + 4.0);
  constexpr int kMargin_px = 2;
  if (k > 0.0) {
    return {std::clamp(static_cast<int>(std::floor(u_threshold)) - kMargin_px, 0, width), width};
  }
  return {0, std::clamp(static_cast<int>(std::ceil(u_threshold)) + kMargin_px + 1, 0, width)};
}

float DepthRenderer::NetDepth(int net, const Eigen::Vector3d& p_WC, const Eigen::Vector3d& d_W,
                              const Eigen::Vector3d& step_u_W, const Eigen::Vector3d& step_v_W,
                              float nearest_m) const {
  const CordMesh mesh{arena_.net_mesh_m, arena_.net_cord_m};
  const double cord_per_mesh = arena_.net_cord_m / arena_.net_mesh_m;
  const int normal = net / 2;
  const int along = 1 - normal;
  const double extent_m = normal == 0 ? arena_.width_m : arena_.length_m;
  if (std::abs(d_W[normal]) < 1e-12) return nearest_m;
  const double plane_m = NetPlane_m(net);
  if ((plane_m - p_WC[normal]) * d_W[normal] <= 0.0) return nearest_m;  // behind
  const double inv_d_n = 1.0 / d_W[normal];
  const double z = (plane_m - p_WC[normal]) * inv_d_n;
  // The range is at least the depth: beyond the opaque range no net counts.
  if (!(z > 0.0) || z >= nearest_m || z > net_opaque_range_m_) return nearest_m;
  const Eigen::Vector3d q_W = p_WC + z * d_W;
  if (q_W[along] < 0.0 || q_W[along] > extent_m || q_W.z() < 0.0 || q_W.z() > arena_.height_m) {
    return nearest_m;
  }
  // The pixel's footprint on the net: its image steps moved along the ray onto the plane.
  const Eigen::Vector3d du_W = z * (step_u_W - d_W * (step_u_W[normal] * inv_d_n));
  const Eigen::Vector3d dv_W = z * (step_v_W - d_W * (step_v_W[normal] * inv_d_n));
  const double span_along_m = std::abs(du_W[along]) + std::abs(dv_W[along]);
  const double span_up_m = std::abs(du_W.z()) + std::abs(dv_W.z());
  const double inv_along = 1.0 / span_along_m;
  const double inv_up = 1.0 / span_up_m;
  // A span s meets at most s / mesh + 1 cords, so covers at most cord / mesh + cord / s of
  // itself: far away (wide footprints) that bound already says "see-through".
  const double most_along = std::min(1.0, cord_per_mesh + mesh.cord_m * inv_along);
  const double most_up = std::min(1.0, cord_per_mesh + mesh.cord_m * inv_up);
  if (1.0 - (1.0 - most_along) * (1.0 - most_up) < spec_.net_coverage_min) return nearest_m;
  const double open_along =
      1.0 - mesh.Coverage(q_W[along] - 0.5 * span_along_m, span_along_m, inv_along);
  const double open_up = 1.0 - mesh.Coverage(q_W.z() - 0.5 * span_up_m, span_up_m, inv_up);
  return 1.0 - open_along * open_up >= spec_.net_coverage_min ? static_cast<float>(z) : nearest_m;
}

void DepthRenderer::Measure(cv::Mat& depth_m) {
  const int width = static_cast<int>(x_n_.size());
  const int height = static_cast<int>(y_n_.size());
  depth_m.create(height, width, CV_32FC1);
  const std::vector<float>& quantiles = NormalQuantiles();
  const auto invalid_below = static_cast<std::uint64_t>(spec_.invalid_fraction * 4294967296.0);
  const auto edge = [&](float z, float neighbour) {
    return neighbour < kNoSurface &&
           std::abs(neighbour - z) > std::max(spec_.edge_min_m, spec_.edge_fraction * z);
  };
  for (int v = 0; v < height; ++v) {
    const float* ideal = &ideal_m_[static_cast<std::size_t>(v) * width];
    float* out = depth_m.ptr<float>(v);
    for (int u = 0; u < width; ++u) {
      const float z = ideal[u];
      out[u] = 0.0f;
      if (!(z >= spec_.min_depth_m && z <= spec_.max_depth_m)) continue;
      if ((u > 0 && edge(z, ideal[u - 1])) || (u + 1 < width && edge(z, ideal[u + 1])) ||
          (v > 0 && edge(z, ideal[u - width])) || (v + 1 < height && edge(z, ideal[u + width]))) {
        continue;
      }
      // One draw per valid pixel: its top 16 bits pick the normal, its low 32 the dropout.
      const std::uint64_t draw = noise_();
      if ((draw & 0xffffffffu) < invalid_below) continue;
      const float unit_normal = quantiles[draw >> (64 - kQuantileBits)];
      out[u] = z + static_cast<float>(noise_per_m2_) * z * z * unit_normal;
    }
  }
}

}  // namespace talon::sim
