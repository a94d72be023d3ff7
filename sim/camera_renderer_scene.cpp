// CameraRenderer's backdrop: the sky, the ground and its texture, and the nets.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <utility>

#include "sim/camera_renderer.hpp"
#include "sim/level_blend.hpp"

namespace talon::sim {
namespace {

constexpr double kGroundExtent_m = 5000.0;
constexpr double kDetailRange_m = 300.0;
// Sand and gravel, tracks, the painted take-off zone, the nets' dark cords and posts.
const Colour kGroundAlbedo{134, 125, 85};
const Colour kTrackAlbedo{112, 103, 72};
const Colour kTakeoffAlbedo{180, 180, 180};
const Colour kNetAlbedo{50, 50, 50};
const Colour kPostAlbedo{70, 70, 70};
// Finer cells of texture near the camera, where the large patches leave the ground flat.
constexpr double kCell_m = 1.5;
constexpr double kCellRange_m = 18.0;
// Cords are drawn one by one where the mesh spans at least this many pixels; beyond, the
// net is a see-through darkening of its coverage, so the mesh never aliases into moire.
constexpr double kMinResolvedMesh_px = 10.0;

std::vector<Eigen::Vector3d> Rectangle_W(double x0, double y0, double x1, double y1) {
  return {{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}};
}

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double Unit(std::uint64_t& state) {
  state = SplitMix64(state);
  return static_cast<double>(state >> 11) * 0x1.0p-53;
}

// [begin, end) of bytes holding every non-zero byte of bytes[0, count), found a block of 32
// at a time, then a byte at a time; empty if all are zero.
std::pair<int, int> NonZeroSpan(const std::uint8_t* bytes, int count) {
  constexpr int kBlock = 32;
  auto zero = [&](int i) {
    std::uint64_t word[4];
    std::memcpy(word, bytes + i, kBlock);
    return (word[0] | word[1] | word[2] | word[3]) == 0;
  };
  int begin = 0;
  while (begin + kBlock <= count && zero(begin))
    begin += kBlock;
  while (begin < count && bytes[begin] == 0)
    ++begin;
  if (begin == count) return {0, 0};
  int end = count;
  while (end - kBlock >= begin && zero(end - kBlock))
    end -= kBlock;
  while (bytes[end - 1] == 0)
    --end;
  return {begin, end};
}

}  // namespace

void CameraRenderer::DrawSky(const Eigen::Isometry3d& X_CW, const LightingSpec& lighting,
                             cv::Mat& image) {
  // Up in C: a ray d_C has elevation asin(up_C . d_C).
  const Eigen::Vector3d up_C = X_CW.linear().col(2);
  // An exposure within 1 % of the painted one shifts the sky by under 2.5 levels, less than
  // the sensor's noise: keep it.
  const bool same = sky_.size() == image.size() && (up_C - sky_up_C_).norm() < 1e-9 &&
                    std::abs(exposure_scale_ / sky_scale_ - 1.0) < 0.01 &&
                    lighting.sky_zenith == sky_zenith_ && lighting.sky_horizon == sky_horizon_;
  if (!same) {
    sky_.create(image.size(), CV_8UC3);
    sky_rows_ = PaintSky(up_C, lighting, sky_);
    sky_up_C_ = up_C;
    sky_scale_ = exposure_scale_;
    sky_zenith_ = lighting.sky_zenith;
    sky_horizon_ = lighting.sky_horizon;
  }
  sky_.rowRange(0, sky_rows_).copyTo(image.rowRange(0, sky_rows_));
}

int CameraRenderer::PaintSky(const Eigen::Vector3d& up_C, const LightingSpec& lighting,
                             cv::Mat& image) const {
  const perception::PinholeCamera& camera = render_camera();
  const cv::Scalar horizon = Shade(lighting.sky_horizon, 1.0);
  const cv::Scalar zenith = Shade(lighting.sky_zenith, 1.0);
  // The gradient is smooth: exact at five points a row, linear between them. Rows wholly
  // below the horizon are left to the ground, which covers them.
  constexpr int kSamples = 5;
  constexpr double kBelowHorizon = -0.02;  // sin of the elevation
  const int last = image.cols - 1;
  const int span = (last + kSamples - 2) / (kSamples - 1);
  std::array<Eigen::Vector3f, kSamples> samples;
  int sky_rows = 0;
  for (int row = 0; row < image.rows; ++row) {
    bool sky = false;
    for (int k = 0; k < kSamples; ++k) {
      const double u = std::min(k * span, last);
      const double sin_elevation = up_C.dot(camera.PixelToRay_C({u, row}));
      sky = sky || sin_elevation > kBelowHorizon;
      const cv::Scalar c = horizon + (zenith - horizon) * std::sqrt(std::max(0.0, sin_elevation));
      samples[k] = Eigen::Vector3d(c[0], c[1], c[2]).cast<float>();
    }
    if (!sky) {
      image.row(row).setTo(horizon);
      continue;
    }
    sky_rows = row + 1;
    cv::Vec3b* pixel = image.ptr<cv::Vec3b>(row);
    for (int k = 0; k + 1 < kSamples; ++k) {
      const int begin = k * span;
      const int end = std::min((k + 1) * span, last + 1);
      const Eigen::Vector3f step = (samples[k + 1] - samples[k]) / static_cast<float>(span);
      Eigen::Vector3f c = samples[k] + Eigen::Vector3f::Constant(0.5f);  // rounds on truncation
      for (int col = begin; col < end; ++col, c += step) {
        pixel[col] = cv::Vec3b(static_cast<std::uint8_t>(std::clamp(c.x(), 0.0f, 255.0f)),
                               static_cast<std::uint8_t>(std::clamp(c.y(), 0.0f, 255.0f)),
                               static_cast<std::uint8_t>(std::clamp(c.z(), 0.0f, 255.0f)));
      }
    }
  }
  return sky_rows;
}

void CameraRenderer::DrawGround(const Eigen::Isometry3d& X_CW, const LightingSpec& lighting,
                                cv::Mat& image) {
  const Eigen::Vector3d p_WC = X_CW.inverse().translation();
  const double irradiance =
      lighting.ambient +
      lighting.sun_intensity * std::max(0.0, std::sin(lighting.sun_elevation_rad));
  const cv::Scalar lit_ground = Shade(kGroundAlbedo, irradiance);
  const double e = kGroundExtent_m;
  FillPolygon_W(X_CW, Rectangle_W(p_WC.x() - e, p_WC.y() - e, p_WC.x() + e, p_WC.y() + e),
                lit_ground, image);
  if (p_WC.z() <= 0.0) return;
  for (const GroundPatch& patch : patches_) {
    if ((patch.corners_W[0] - p_WC).head<2>().norm() > kDetailRange_m) continue;
    FillPolygon_W(X_CW, patch.corners_W, lit_ground * patch.brightness, image);
  }
  DrawGroundCells(X_CW, lit_ground, image);
  // Tracks every 10 m give the ground a perspective grid.
  const cv::Scalar track = Shade(kTrackAlbedo, irradiance);
  const double half_m = 0.3;
  for (double x = 0.0; x <= arena_.length_m + 1e-9; x += 10.0) {
    FillPolygon_W(X_CW, Rectangle_W(x - half_m, -30.0, x + half_m, arena_.width_m + 30.0), track,
                  image);
  }
  for (double y = 0.0; y <= arena_.width_m + 1e-9; y += 10.0) {
    FillPolygon_W(X_CW, Rectangle_W(-30.0, y - half_m, arena_.length_m + 30.0, y + half_m), track,
                  image);
  }
  const Eigen::Vector2d& t0 = arena_.takeoff_min_W;
  const Eigen::Vector2d t1 = t0 + arena_.takeoff_size_m;
  FillPolygon_W(X_CW, Rectangle_W(t0.x(), t0.y(), t1.x(), t1.y()),
                Shade(kTakeoffAlbedo, irradiance), image);
}

const CameraRenderer::GroundPatch& CameraRenderer::GroundCellAt(int i, int j) {
  // Drawn from the hash once and kept: the five corners' sines and cosines were a tenth of the
  // ground's cost, and the cells near a camera are the same from frame to frame.
  const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) |
                            static_cast<std::uint32_t>(j);
  const auto [at, added] = ground_cells_.try_emplace(key);
  GroundPatch& cell = at->second;
  if (!added) return cell;
  const Eigen::Vector3d corner((i + 0.5) * kCell_m, (j + 0.5) * kCell_m, 0.0);
  std::uint64_t state = texture_seed_ ^ (static_cast<std::uint64_t>(i) * 0x9e3779b97f4a7c15ULL) ^
                        (static_cast<std::uint64_t>(j) * 0xc2b2ae3d27d4eb4fULL);
  const Eigen::Vector3d centre =
      corner + kCell_m * Eigen::Vector3d(Unit(state) - 0.5, Unit(state) - 0.5, 0.0);
  const double size_m = 0.25 + 0.45 * Unit(state);
  const double angle_rad = 6.283185307179586 * Unit(state);
  for (int k = 0; k < 5; ++k) {
    const double a = angle_rad + k * 1.2566370614359172;
    cell.corners_W.push_back(centre + size_m * (0.6 + 0.4 * Unit(state)) *
                                          Eigen::Vector3d(std::cos(a), std::sin(a), 0.0));
  }
  cell.brightness = 0.82 + 0.36 * Unit(state);
  return cell;
}

void CameraRenderer::DrawGroundCells(const Eigen::Isometry3d& X_CW, const cv::Scalar& lit_ground,
                                     cv::Mat& image) {
  // Each cell of a fixed world grid holds one small pentagon whose place, size and shade are a
  // hash of the texture seed and the cell: the same ground from every camera and every frame.
  const Eigen::Vector3d p_WC = X_CW.inverse().translation();
  const int x0 = static_cast<int>(std::floor((p_WC.x() - kCellRange_m) / kCell_m));
  const int y0 = static_cast<int>(std::floor((p_WC.y() - kCellRange_m) / kCell_m));
  const int cells = static_cast<int>(std::ceil(2.0 * kCellRange_m / kCell_m)) + 1;
  for (int i = x0; i < x0 + cells; ++i) {
    for (int j = y0; j < y0 + cells; ++j) {
      const Eigen::Vector3d corner((i + 0.5) * kCell_m, (j + 0.5) * kCell_m, 0.0);
      if ((corner - p_WC).head<2>().norm() > kCellRange_m) continue;
      // Out of view by more than a cell: behind the camera or beyond a side of the frustum.
      const Eigen::Vector3d corner_C = X_CW * corner;
      if (corner_C.z() < -kCell_m) continue;
      if (std::any_of(frustum_normals_C_.begin(), frustum_normals_C_.end(),
                      [&](const Eigen::Vector3d& n) { return n.dot(corner_C) < -kCell_m; })) {
        continue;
      }
      const GroundPatch& cell = GroundCellAt(i, j);
      FillPolygon_W(X_CW, cell.corners_W, lit_ground * cell.brightness, image);
    }
  }
}

void CameraRenderer::DrawNets(const Eigen::Isometry3d& X_CW, const LightingSpec& lighting,
                              cv::Mat& image) {
  const double L = arena_.length_m;
  const double W = arena_.width_m;
  const double H = arena_.height_m;
  const Eigen::Vector3d corners[4] = {{0, 0, 0}, {L, 0, 0}, {L, W, 0}, {0, W, 0}};
  // The alpha has a byte per channel so the blend below runs over plain bytes. It is zero
  // between frames: the blend clears what it used.
  if (net_alpha_.size() != image.size()) {
    net_alpha_.create(image.rows, image.cols, CV_8UC3);
    net_alpha_.setTo(cv::Scalar::all(0));
  }
  // The nets' albedo is grey under white light, so one level serves the three channels.
  const double irradiance =
      lighting.ambient + 0.5 * lighting.sun_intensity * std::cos(lighting.sun_elevation_rad);
  const int cord = cv::saturate_cast<int>(Shade(kNetAlbedo, irradiance)[1]);
  bool cords = false;
  for (int side = 0; side < 4; ++side)
    cords =
        DrawNetSide(X_CW, corners[side], corners[(side + 1) % 4], cord, image, net_alpha_) || cords;
  // image += (cord - image) * alpha / 256 where cords were drawn: the mesh lets the scene behind
  // show through.
  const int count = 3 * image.cols;
  for (int row = 0; cords && row < image.rows; ++row) {
    std::uint8_t* alpha = net_alpha_.ptr<std::uint8_t>(row);
    const auto [i0, i1] = NonZeroSpan(alpha, count);
    if (i0 == i1) continue;
    BlendTowardsLevel(cord, alpha + i0, image.ptr<std::uint8_t>(row) + i0, i1 - i0);
    std::fill(alpha + i0, alpha + i1, std::uint8_t{0});
  }
  // The posts that hold the nets every 10 m, and the ropes along their tops and middles.
  const cv::Scalar post = Shade(kPostAlbedo, irradiance);
  for (int side = 0; side < 4; ++side) {
    const Eigen::Vector3d& a = corners[side];
    const Eigen::Vector3d& b = corners[(side + 1) % 4];
    const int posts = std::max(1, static_cast<int>(std::lround((b - a).norm() / 10.0)));
    for (int k = 0; k < posts; ++k) {
      const Eigen::Vector3d foot = a + (b - a) * (static_cast<double>(k) / posts);
      DrawSegment_W(X_CW, foot, foot + Eigen::Vector3d(0, 0, H), 0.1, post, image);
    }
    for (const double z : {0.5 * H, H}) {
      DrawSegment_W(X_CW, a + Eigen::Vector3d(0, 0, z), b + Eigen::Vector3d(0, 0, z), 0.03, post,
                    image);
    }
  }
}

bool CameraRenderer::DrawNetSide(const Eigen::Isometry3d& X_CW, const Eigen::Vector3d& a_W,
                                 const Eigen::Vector3d& b_W, int cord_level, cv::Mat& image,
                                 cv::Mat& alpha) const {
  const double H = arena_.height_m;
  const double mesh_m = arena_.net_mesh_m;
  const double cord_m = arena_.net_cord_m;
  const Eigen::Vector3d p_WC = X_CW.inverse().translation();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const double length_m = (b_W - a_W).norm();
  const Eigen::Vector3d along = (b_W - a_W) / length_m;
  const double s_camera = (p_WC - a_W).dot(along);
  const double off_m = (p_WC - a_W - s_camera * along).head<2>().norm();
  // A square mesh of cords c thick every m covers 1 - (1 - c / m)^2 of the net.
  const double open = 1.0 - cord_m / mesh_m;
  const int coverage = cv::saturate_cast<std::uint8_t>(255.0 * (1.0 - open * open));
  // The even part blends straight into the image. From inside the arena a ray leaves through
  // one side only; one from outside that crosses two is darkened by both, as its light is.
  auto fill = [&](double s0, double s1, double z0, double z1) {
    if (s1 - s0 <= 1e-9 || z1 - z0 <= 1e-9) return;
    BlendPolygon_W(X_CW,
                   {a_W + s0 * along + z0 * up, a_W + s1 * along + z0 * up,
                    a_W + s1 * along + z1 * up, a_W + s0 * along + z1 * up},
                   cord_level, coverage, image);
  };
  const double resolved_m = render_camera().intrinsics().fx_px * mesh_m / kMinResolvedMesh_px;
  if (off_m >= resolved_m) {
    fill(0.0, length_m, 0.0, H);
    return false;
  }
  // Within resolved_m of the camera (a square about its nearest point on the net) the cords
  // are drawn; the rest of the net is the even darkening.
  const double half_m = std::sqrt(resolved_m * resolved_m - off_m * off_m);
  const double s0 = std::clamp(s_camera - half_m, 0.0, length_m);
  const double s1 = std::clamp(s_camera + half_m, 0.0, length_m);
  const double z0 = std::clamp(p_WC.z() - half_m, 0.0, H);
  const double z1 = std::clamp(p_WC.z() + half_m, 0.0, H);
  fill(0.0, s0, 0.0, H);
  fill(s1, length_m, 0.0, H);
  fill(s0, s1, 0.0, z0);
  fill(s0, s1, z1, H);
  const cv::Scalar opaque = cv::Scalar::all(255.0);
  for (double s = std::ceil(s0 / mesh_m) * mesh_m; s <= s1; s += mesh_m) {
    DrawSegment_W(X_CW, a_W + s * along + z0 * up, a_W + s * along + z1 * up, cord_m, opaque, alpha,
                  /*coverage=*/true);
  }
  for (double z = std::ceil(z0 / mesh_m) * mesh_m; z <= z1; z += mesh_m) {
    DrawSegment_W(X_CW, a_W + s0 * along + z * up, a_W + s1 * along + z * up, cord_m, opaque, alpha,
                  /*coverage=*/true);
  }
  return true;
}

}  // namespace talon::sim
