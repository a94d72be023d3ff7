#include "control/geometry/convex_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "control/common/require.hpp"

namespace talon::control {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double SignedArea(const std::vector<Eigen::Vector2d>& corners) {
  double twice_area = 0.0;
  for (size_t i = 0; i < corners.size(); ++i) {
    twice_area += Cross(corners[i], corners[(i + 1) % corners.size()]);
  }
  return 0.5 * twice_area;
}

// Relative tolerance for "collinear" and "repeated", scaled by the polygon's size so that a
// 100 m arena and a 1 m cell are judged alike.
double Scale(const std::vector<Eigen::Vector2d>& corners) {
  double scale = 1e-300;
  for (const auto& c : corners)
    scale = std::max(scale, c.cwiseAbs().maxCoeff());
  for (size_t i = 0; i < corners.size(); ++i) {
    scale = std::max(scale, (corners[i] - corners[(i + 1) % corners.size()]).norm());
  }
  return scale;
}

std::vector<Eigen::Vector2d> DropRepeatedAndCollinear(std::vector<Eigen::Vector2d> corners) {
  const double eps = 1e-9 * Scale(corners);
  bool changed = true;
  while (changed && corners.size() >= 3) {
    changed = false;
    for (size_t i = 0; i < corners.size() && corners.size() >= 3; ++i) {
      const size_t n = corners.size();
      const Eigen::Vector2d& prev = corners[(i + n - 1) % n];
      const Eigen::Vector2d& next = corners[(i + 1) % n];
      const Eigen::Vector2d& here = corners[i];
      const bool repeated = (here - prev).norm() <= eps;
      // Collinear only when `here` lies between its neighbours; a spike back along the edge
      // is a non-convexity and must be reported, not smoothed away.
      const bool between =
          std::abs(Cross(here - prev, next - here)) <= eps * (next - prev).norm() &&
          (here - prev).dot(next - here) >= 0.0;
      if (repeated || between) {
        corners.erase(corners.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        break;
      }
    }
  }
  return corners;
}

}  // namespace

ConvexPolygon::ConvexPolygon(std::vector<Eigen::Vector2d> corners_W) {
  TALON_CONTROL_REQUIRE(corners_W.size() >= 3,
                        "a polygon needs at least 3 corners, got " << corners_W.size());
  for (size_t i = 0; i < corners_W.size(); ++i) {
    TALON_CONTROL_REQUIRE(corners_W[i].allFinite(), "polygon corner " << i << " is not finite ("
                                                                      << corners_W[i].x() << ", "
                                                                      << corners_W[i].y() << ")");
  }
  const size_t given = corners_W.size();
  corners_W = DropRepeatedAndCollinear(std::move(corners_W));
  TALON_CONTROL_REQUIRE(corners_W.size() >= 3, "polygon has zero area: of its "
                                                   << given
                                                   << " corners fewer than 3 are distinct "
                                                      "and not collinear");
  if (SignedArea(corners_W) < 0.0) std::reverse(corners_W.begin(), corners_W.end());
  const size_t n = corners_W.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& prev = corners_W[(i + n - 1) % n];
    const Eigen::Vector2d& here = corners_W[i];
    const Eigen::Vector2d& next = corners_W[(i + 1) % n];
    TALON_CONTROL_REQUIRE(Cross(here - prev, next - here) > 0.0,
                          "polygon is not convex at corner (" << here.x() << ", " << here.y()
                                                              << "): it turns the other way");
  }
  // Every corner turning left is not enough: a star polygon winds more than once.
  double turned_rad = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = corners_W[(i + 1) % n] - corners_W[i];
    const Eigen::Vector2d b = corners_W[(i + 2) % n] - corners_W[(i + 1) % n];
    turned_rad += std::atan2(Cross(a, b), a.dot(b));
  }
  TALON_CONTROL_REQUIRE(turned_rad < 2.0 * std::numbers::pi + 1e-6,
                        "polygon is not convex: its boundary crosses itself");
  TALON_CONTROL_REQUIRE(SignedArea(corners_W) > 0.0, "polygon has zero area");
  corners_W_ = std::move(corners_W);
}

ConvexPolygon ConvexPolygon::Box(const Eigen::Vector2d& min_W, const Eigen::Vector2d& max_W) {
  TALON_CONTROL_REQUIRE(min_W.allFinite() && max_W.allFinite(), "box corners must be finite");
  TALON_CONTROL_REQUIRE(max_W.x() > min_W.x() && max_W.y() > min_W.y(),
                        "box needs max > min on both axes, got min ("
                            << min_W.x() << ", " << min_W.y() << ") max (" << max_W.x() << ", "
                            << max_W.y() << ")");
  return ConvexPolygon({min_W, {max_W.x(), min_W.y()}, max_W, {min_W.x(), max_W.y()}});
}

double ConvexPolygon::Area_m2() const {
  return SignedArea(corners_W_);
}

Eigen::Vector2d ConvexPolygon::Centroid_W() const {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double twice_area = 0.0;
  for (size_t i = 0; i < corners_W_.size(); ++i) {
    const Eigen::Vector2d& a = corners_W_[i];
    const Eigen::Vector2d& b = corners_W_[(i + 1) % corners_W_.size()];
    const double cross = Cross(a, b);
    sum += (a + b) * cross;
    twice_area += cross;
  }
  return sum / (3.0 * twice_area);
}

std::vector<HalfPlane> ConvexPolygon::EdgeHalfPlanes() const {
  std::vector<HalfPlane> planes;
  planes.reserve(corners_W_.size());
  for (size_t i = 0; i < corners_W_.size(); ++i) {
    const Eigen::Vector2d& a = corners_W_[i];
    const Eigen::Vector2d edge = corners_W_[(i + 1) % corners_W_.size()] - a;
    // Counter-clockwise corners: the outward normal is the edge turned clockwise.
    planes.push_back(HalfPlane::Through(a, Eigen::Vector2d(edge.y(), -edge.x())));
  }
  return planes;
}

double ConvexPolygon::SignedDistance_m(const Eigen::Vector2d& p_W) const {
  double distance = std::numeric_limits<double>::infinity();
  for (const HalfPlane& plane : EdgeHalfPlanes()) {
    distance = std::min(distance, plane.DistanceInside(p_W));
  }
  return distance;
}

bool ConvexPolygon::Contains(const Eigen::Vector2d& p_W, double tolerance_m) const {
  return SignedDistance_m(p_W) >= -tolerance_m;
}

std::optional<ConvexPolygon> ConvexPolygon::Clip(const HalfPlane& half_plane) const {
  // Sutherland-Hodgman against one plane.
  std::vector<Eigen::Vector2d> kept;
  const size_t n = corners_W_.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = corners_W_[i];
    const Eigen::Vector2d& b = corners_W_[(i + 1) % n];
    const double da = half_plane.DistanceInside(a);
    const double db = half_plane.DistanceInside(b);
    if (da >= 0.0) kept.push_back(a);
    if ((da >= 0.0) != (db >= 0.0)) kept.push_back(a + (b - a) * (da / (da - db)));
  }
  kept = DropRepeatedAndCollinear(std::move(kept));
  if (kept.size() < 3 || SignedArea(kept) <= 1e-12 * Area_m2()) return std::nullopt;
  return ConvexPolygon(std::move(kept));
}

ConvexPolygon ConvexPolygon::Inset(double margin_m) const {
  TALON_CONTROL_REQUIRE(std::isfinite(margin_m) && margin_m >= 0.0,
                        "inset margin must be finite and >= 0, got " << margin_m);
  std::optional<ConvexPolygon> inset = *this;
  for (HalfPlane plane : EdgeHalfPlanes()) {
    plane.offset_m -= margin_m;
    inset = inset->Clip(plane);
    TALON_CONTROL_REQUIRE(inset.has_value(),
                          "a margin of " << margin_m << " m leaves nothing of the polygon");
  }
  return *inset;
}

Eigen::Vector2d ConvexPolygon::ExtentAlong(const Eigen::Vector2d& direction_W) const {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  for (const auto& c : corners_W_) {
    lo = std::min(lo, direction_W.dot(c));
    hi = std::max(hi, direction_W.dot(c));
  }
  return {lo, hi};
}

std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> ConvexPolygon::ClipSegment(
    const Eigen::Vector2d& a_W, const Eigen::Vector2d& b_W) const {
  // Cyrus-Beck: narrow [t_in, t_out] of a + t (b - a) against each edge's half-plane.
  double t_in = 0.0;
  double t_out = 1.0;
  const Eigen::Vector2d ab = b_W - a_W;
  for (const HalfPlane& plane : EdgeHalfPlanes()) {
    const double inside_at_a = plane.DistanceInside(a_W);
    const double rate = -plane.normal_W.dot(ab);  // d(distance inside)/dt
    if (std::abs(rate) < 1e-15) {
      if (inside_at_a < 0.0) return std::nullopt;
      continue;
    }
    const double t = -inside_at_a / rate;
    if (rate > 0.0) {
      t_in = std::max(t_in, t);
    } else {
      t_out = std::min(t_out, t);
    }
  }
  if (t_out - t_in <= 1e-12) return std::nullopt;
  return std::make_pair(Eigen::Vector2d(a_W + t_in * ab), Eigen::Vector2d(a_W + t_out * ab));
}

Eigen::Vector2d ConvexPolygon::LongestEdgeDirection_W() const {
  Eigen::Vector2d longest = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < corners_W_.size(); ++i) {
    const Eigen::Vector2d edge = corners_W_[(i + 1) % corners_W_.size()] - corners_W_[i];
    // Strictly longer, so that of equal edges the first one wins and the choice is stable.
    if (edge.norm() > longest.norm() * (1.0 + 1e-9)) longest = edge;
  }
  return longest.normalized();
}

std::optional<ConvexPolygon> ConvexPolygon::Hull(std::vector<Eigen::Vector2d> points_W) {
  for (size_t i = 0; i < points_W.size(); ++i) {
    TALON_CONTROL_REQUIRE(points_W[i].allFinite(), "hull point " << i << " is not finite ("
                                                                 << points_W[i].x() << ", "
                                                                 << points_W[i].y() << ")");
  }
  const auto less = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  };
  std::sort(points_W.begin(), points_W.end(), less);
  points_W.erase(std::unique(points_W.begin(), points_W.end()), points_W.end());
  if (points_W.size() < 3) return std::nullopt;
  // Lower chain left to right, then upper chain right to left; popping on cross <= 0 keeps
  // only strict left turns, so collinear points are dropped.
  std::vector<Eigen::Vector2d> hull(2 * points_W.size());
  size_t k = 0;
  const auto build = [&](size_t floor, const Eigen::Vector2d& p) {
    while (k >= floor + 2 && Cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0.0)
      --k;
    hull[k++] = p;
  };
  for (const auto& p : points_W)
    build(0, p);
  const size_t lower_size = k - 1;
  for (size_t i = points_W.size() - 1; i-- > 0;)
    build(lower_size, points_W[i]);
  hull.resize(k - 1);  // The last point repeats the first.
  if (hull.size() < 3) return std::nullopt;
  double scale_m = 0.0;
  for (const Eigen::Vector2d& corner : hull)
    scale_m = std::max(scale_m, (corner - hull[0]).norm());
  // Nearly collinear points have a hull the constructor would reject as having no area.
  if (2.0 * SignedArea(hull) <= 1e-9 * scale_m * scale_m) return std::nullopt;
  return ConvexPolygon(std::move(hull));
}

}  // namespace talon::control
