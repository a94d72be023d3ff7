#include "nodes/world_model/world_model.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace talon::nodes {
namespace {

/// One standard deviation of a single-frame estimate: the larger of its error along the ray
/// and across it.
double EstimateSigma_m(const perception::BalloonEstimate& estimate) {
  return std::max({estimate.range_sigma_m, estimate.range_m * estimate.bearing_sigma_rad, 0.05});
}

// PoppedCount compares every place of two beliefs: a bound on the list bounds its cost.
constexpr int kMaxPlacesLimit = 1024;

// Whether p_W is within within_m of where the belief is now or was at any kept place.
bool NearAnyPlace(const Eigen::Vector2d& p_W, const BelievedBalloon& belief, double within_m) {
  const auto near = [&](const Eigen::Vector2d& q_W) { return (p_W - q_W).norm() < within_m; };
  return near(belief.p_W.head<2>()) ||
         std::any_of(belief.places_W.begin(), belief.places_W.end(), near);
}

// Whether a and b were ever believed within within_m of each other, not necessarily at once.
bool BelievedWithin(const BelievedBalloon& a, const BelievedBalloon& b, double within_m) {
  return NearAnyPlace(a.p_W.head<2>(), b, within_m) ||
         std::any_of(a.places_W.begin(), a.places_W.end(),
                     [&](const Eigen::Vector2d& p_W) { return NearAnyPlace(p_W, b, within_m); });
}

}  // namespace

WorldModel::WorldModel(const Params& params) : params_(params) {
  if (!(params.gate_m > 0.0) || !(params.sigma_floor_m > 0.0) || !(params.popped_gate_m >= 0.0) ||
      !(params.max_range_m > 0.0) || params.refuted_after < 1 ||
      !(params.parallax_min_span_deg > 0.0) || !(params.parallax_agree_ratio > 1.0) ||
      !(params.parallax_refute_ratio >= params.parallax_agree_ratio) ||
      !(params.parallax_forget_after_s > 0.0) || !(params.clutter_ray_tolerance_m >= 0.0) ||
      !(params.clutter_ray_fraction >= 0.0) || !(params.same_popped_balloon_m >= 0.0) ||
      !(params.place_within_m >= 0.0) || !(params.place_step_m > 0.0) || params.max_places < 1 ||
      params.max_places > kMaxPlacesLimit) {
    throw std::invalid_argument(
        "WorldModel: gate_m, sigma_floor_m, max_range_m, refuted_after, parallax_min_span_deg, "
        "parallax_forget_after_s, place_step_m and max_places must be positive (max_places at "
        "most " +
        std::to_string(kMaxPlacesLimit) +
        "), parallax_agree_ratio above 1 and parallax_refute_ratio not below it, "
        "popped_gate_m, clutter_ray_tolerance_m, clutter_ray_fraction, same_popped_balloon_m "
        "and place_within_m not negative");
  }
}

void WorldModel::NoteVehicleAt(const Eigen::Vector3d& p_W_vehicle) {
  for (BelievedBalloon& belief : balloons_) {
    const double horizontal_m = (belief.p_W - p_W_vehicle).head<2>().norm();
    belief.closest_approach_m = std::min(belief.closest_approach_m, horizontal_m);
  }
}

void WorldModel::LoseSight() {
  for (BelievedBalloon& belief : balloons_)
    belief.in_view = false;
}

void WorldModel::Update(const std::vector<perception::BalloonEstimate>& estimates, double time_s) {
  LoseSight();  // each frame says afresh what is in view
  for (auto it = track_rays_.begin(); it != track_rays_.end();) {
    it = time_s - it->second.last_seen_s > params_.parallax_forget_after_s ? track_rays_.erase(it)
                                                                           : std::next(it);
  }
  for (const perception::BalloonEstimate& estimate : estimates) {
    if (!estimate.p_WT.allFinite()) continue;
    const ParallaxVerdict parallax = Parallax(estimate, time_s);
    const bool refuted_by_parallax =
        parallax == ParallaxVerdict::kRefutes || (!estimate.depth_fused && OnAClutterRay(estimate));
    if (estimate.range_m > params_.max_range_m) continue;
    if (IsClutter(estimate, refuted_by_parallax)) continue;
    BelievedBalloon* belief = Associate(estimate);
    if (belief == nullptr) {
      if (!estimate.confirmed) continue;
      BelievedBalloon born;
      born.id = next_id_++;
      born.p_W = estimate.p_WT;
      born.sigma_m = std::max(EstimateSigma_m(estimate), params_.sigma_floor_m);
      born.first_seen_s = time_s;
      balloons_.push_back(born);
      belief = &balloons_.back();
      belief->sightings = 0;
    } else if (belief->popped) {
      continue;
    } else {
      Fuse(*belief, estimate, time_s);
      // A depth reading that agrees with its size: a balloon after all.
      if (estimate.depth_fused) belief->refuted = false;
    }
    if (estimate.depth_fused || parallax == ParallaxVerdict::kAgrees) belief->verified = true;
    belief->track_id = estimate.track_id;
    belief->last_seen_s = time_s;
    belief->in_view = true;
    belief->pixel_px = Eigen::Vector2d(estimate.box_px.x + 0.5 * estimate.box_px.width,
                                       estimate.box_px.y + 0.5 * estimate.box_px.height);
    belief->box_width_px = estimate.box_px.width;
    belief->range_m = estimate.range_m;
    ++belief->sightings;
    KeepPlace(*belief, estimate.range_m);
  }
  for (BelievedBalloon& belief : balloons_) {
    belief.consecutive_frames = belief.in_view ? belief.consecutive_frames + 1 : 0;
  }
  MergeDuplicates();
}

void WorldModel::MergeDuplicates() {
  // Two tracks of one balloon (a track lost and reborn before the beliefs met) leave two
  // beliefs a sway apart; the older one, seen more, absorbs the other.
  for (std::size_t i = 0; i < balloons_.size(); ++i) {
    for (std::size_t j = i + 1; j < balloons_.size();) {
      BelievedBalloon& keep = balloons_[i];
      const BelievedBalloon& other = balloons_[j];
      const bool same = !other.popped && (keep.p_W - other.p_W).norm() <= params_.merge_distance_m;
      if (!same) {
        ++j;
        continue;
      }
      if (!keep.popped) {
        const double total = keep.sightings + other.sightings;
        if (total > 0) {
          keep.p_W = (keep.sightings * keep.p_W + other.sightings * other.p_W) / total;
        }
        keep.sightings += other.sightings;
        keep.sigma_m = std::min(keep.sigma_m, other.sigma_m);
        keep.attempts = std::max(keep.attempts, other.attempts);
        keep.closest_approach_m = std::min(keep.closest_approach_m, other.closest_approach_m);
        // Clutter and a balloon close together: the balloon's evidence wins.
        keep.refuted = keep.refuted && other.refuted;
        keep.verified = keep.verified || other.verified;
        for (const Eigen::Vector2d& place_W : other.places_W) {
          if (static_cast<int>(keep.places_W.size()) >= params_.max_places) break;
          keep.places_W.push_back(place_W);
        }
        if (other.in_view) {
          keep.in_view = true;
          keep.track_id = other.track_id;
          keep.pixel_px = other.pixel_px;
          keep.box_width_px = other.box_width_px;
          keep.range_m = other.range_m;
          keep.last_seen_s = std::max(keep.last_seen_s, other.last_seen_s);
          keep.consecutive_frames = std::max(keep.consecutive_frames, other.consecutive_frames);
        }
      }
      merged_into_.emplace_back(other.id, keep.id);
      balloons_.erase(balloons_.begin() + static_cast<std::ptrdiff_t>(j));
    }
  }
}

WorldModel::ParallaxVerdict WorldModel::Parallax(const perception::BalloonEstimate& estimate,
                                                 double time_s) {
  if (estimate.track_id < 0 || !estimate.p_WC.allFinite()) return ParallaxVerdict::kUnknown;
  TrackRays& track = track_rays_[estimate.track_id];
  const double vision_range_m =
      estimate.vision_range_m > 0.0 ? estimate.vision_range_m : estimate.range_m;
  // A track whose size jumps has moved to another thing (the tracker matches on image
  // distance alone): its earlier rays are of that other thing.
  if (track.rays.rays() > 0 && track.last_vision_range_m > 0.0 &&
      std::abs(std::log(vision_range_m / track.last_vision_range_m)) > std::log(1.4)) {
    track.rays = perception::RayTriangulation{};
  }
  track.rays.Add(estimate.p_WC, estimate.p_WT - estimate.p_WC);
  track.last_seen_s = time_s;
  track.last_vision_range_m = vision_range_m;
  if (!(vision_range_m > 0.0)) return ParallaxVerdict::kUnknown;
  const std::optional<Eigen::Vector3d> p_W =
      track.rays.Point_W(params_.parallax_min_span_deg * std::numbers::pi / 180.0);
  if (!p_W) return ParallaxVerdict::kUnknown;
  const Eigen::Vector3d to_point_W = *p_W - estimate.p_WC;
  if (to_point_W.dot(estimate.p_WT - estimate.p_WC) <= 0.0) return ParallaxVerdict::kUnknown;
  const double ratio = to_point_W.norm() / vision_range_m;
  // An agreeing depth reading outweighs the rays (a track's earlier rays may be of clutter).
  if (ratio > params_.parallax_refute_ratio && !estimate.depth_fused) {
    return ParallaxVerdict::kRefutes;
  }
  if (ratio <= params_.parallax_agree_ratio && ratio >= 1.0 / params_.parallax_agree_ratio) {
    return ParallaxVerdict::kAgrees;
  }
  return ParallaxVerdict::kUnknown;
}

bool WorldModel::OnAClutterRay(const perception::BalloonEstimate& estimate) const {
  const Eigen::Vector3d ray_W = estimate.p_WT - estimate.p_WC;
  const double range_m = ray_W.norm();
  if (!(range_m > 0.0) || !estimate.p_WC.allFinite()) return false;
  const Eigen::Vector3d direction_W = ray_W / range_m;
  for (const Eigen::Vector3d& p_W_clutter : clutter_W_) {
    const Eigen::Vector3d to_clutter_W = p_W_clutter - estimate.p_WC;
    const double along_m = to_clutter_W.dot(direction_W);
    if (along_m <= params_.parallax_refute_ratio * range_m) continue;
    const double off_m = (to_clutter_W - along_m * direction_W).norm();
    if (off_m <=
        std::max(params_.clutter_ray_tolerance_m, params_.clutter_ray_fraction * along_m)) {
      return true;
    }
  }
  return false;
}

void WorldModel::RememberClutter(const perception::BalloonEstimate& estimate) {
  std::optional<Eigen::Vector3d> p_W;
  if (const auto found = track_rays_.find(estimate.track_id); found != track_rays_.end()) {
    p_W = found->second.rays.Point_W(params_.parallax_min_span_deg * std::numbers::pi / 180.0);
  }
  const Eigen::Vector3d ray_W = estimate.p_WT - estimate.p_WC;
  if (!p_W && estimate.depth_refuted && std::isfinite(estimate.depth_refuting_range_m) &&
      ray_W.norm() > 0.0) {
    p_W = estimate.p_WC + ray_W.normalized() * estimate.depth_refuting_range_m;
  }
  if (!p_W || !p_W->allFinite()) return;
  for (const Eigen::Vector3d& known_W : clutter_W_) {
    if ((known_W - *p_W).norm() <= params_.clutter_ray_tolerance_m) return;
  }
  // Bounded: an arena holds a handful of clutter; the oldest goes first.
  constexpr std::size_t kMaxClutter = 64;
  if (clutter_W_.size() == kMaxClutter) clutter_W_.erase(clutter_W_.begin());
  clutter_W_.push_back(*p_W);
}

bool WorldModel::IsClutter(const perception::BalloonEstimate& estimate, bool refuted_by_parallax) {
  const bool refuted_now = estimate.depth_refuted || refuted_by_parallax;
  if (estimate.track_id < 0) return refuted_now;
  // Clutter keeps its track: once the depth camera has refuted a track, its sightings from
  // beyond the depth camera's reach (where nothing refutes them) are clutter's too, and give
  // no new belief to chase.
  const auto found = track_refutations_.find(estimate.track_id);
  if (refuted_now) {
    int& refutations = track_refutations_[estimate.track_id];
    refutations = std::min(refutations + 1, 2 * params_.refuted_after);
    if (refutations == params_.refuted_after) RememberClutter(estimate);
    if (refutations >= params_.refuted_after) {
      for (BelievedBalloon& belief : balloons_) {
        if (belief.track_id == estimate.track_id && !belief.popped) belief.refuted = true;
      }
    }
    return true;
  }
  if (found == track_refutations_.end()) return false;
  if (estimate.depth_fused && --found->second <= 0) {
    track_refutations_.erase(found);
    return false;
  }
  return found->second >= params_.refuted_after;
}

BelievedBalloon* WorldModel::Associate(const perception::BalloonEstimate& estimate) {
  if (estimate.track_id >= 0) {
    for (BelievedBalloon& belief : balloons_) {
      if (belief.track_id != estimate.track_id) continue;
      // The tracker matches boxes on image distance alone, so a track can jump to another
      // balloon behind the one just popped: a track that moved in the world is let go.
      if ((belief.p_W - estimate.p_WT).norm() <= params_.gate_m + 3.0 * belief.sigma_m) {
        return &belief;
      }
      belief.track_id = -1;
      break;
    }
  }
  if (!estimate.confirmed) return nullptr;
  BelievedBalloon* nearest = nullptr;
  double nearest_m = std::numeric_limits<double>::infinity();
  for (BelievedBalloon& belief : balloons_) {
    if (belief.in_view) continue;  // already holds another track of this frame
    const double distance_m = (belief.p_W - estimate.p_WT).norm();
    const double gate_m =
        belief.popped ? params_.popped_gate_m : params_.gate_m + 3.0 * belief.sigma_m;
    if (distance_m <= gate_m && distance_m < nearest_m) {
      nearest = &belief;
      nearest_m = distance_m;
    }
  }
  return nearest;
}

void WorldModel::Fuse(BelievedBalloon& belief, const perception::BalloonEstimate& estimate,
                      double time_s) const {
  (void)time_s;
  const double variance_belief = belief.sigma_m * belief.sigma_m;
  const double sigma_estimate = EstimateSigma_m(estimate);
  const double variance_estimate = sigma_estimate * sigma_estimate;
  const double gain = variance_belief / (variance_belief + variance_estimate);
  belief.p_W += gain * (estimate.p_WT - belief.p_W);
  belief.sigma_m = std::max(std::sqrt(variance_belief * (1.0 - gain)), params_.sigma_floor_m);
}

const BelievedBalloon* WorldModel::Find(int id) const {
  // Later merges can only absorb into ids that exist at their time, so one pass in order
  // follows a chain of merges.
  for (const auto& [merged, absorbing] : merged_into_) {
    if (merged == id) id = absorbing;
  }
  for (const BelievedBalloon& belief : balloons_) {
    if (belief.id == id) return &belief;
  }
  return nullptr;
}

BelievedBalloon* WorldModel::Find(int id) {
  return const_cast<BelievedBalloon*>(std::as_const(*this).Find(id));
}

std::vector<Eigen::Vector3d> WorldModel::PoppedHere_W() const {
  std::vector<Eigen::Vector3d> popped_W;
  for (const BelievedBalloon& belief : balloons_) {
    if (belief.popped && !belief.popped_elsewhere) popped_W.push_back(belief.p_W);
  }
  return popped_W;
}

std::vector<Eigen::Vector3d> WorldModel::Standing_W() const {
  std::vector<Eigen::Vector3d> standing_W;
  for (const BelievedBalloon& belief : balloons_) {
    if (!belief.popped && !belief.refuted) standing_W.push_back(belief.p_W);
  }
  return standing_W;
}

bool WorldModel::Knows(const Eigen::Vector3d& p_W, double within_m) const {
  return std::any_of(balloons_.begin(), balloons_.end(), [&](const BelievedBalloon& belief) {
    return (belief.p_W - p_W).norm() <= within_m;
  });
}

void WorldModel::MarkPoppedElsewhere(const Eigen::Vector3d& p_W) {
  if (!p_W.allFinite()) return;
  BelievedBalloon* nearest = nullptr;
  double nearest_m = params_.team_popped_gate_m;
  for (BelievedBalloon& belief : balloons_) {
    const double distance_m = (belief.p_W - p_W).norm();
    if (distance_m <= nearest_m) {
      nearest = &belief;
      nearest_m = distance_m;
    }
  }
  if (nearest != nullptr) {
    if (!nearest->popped) nearest->popped_elsewhere = true;
    nearest->popped = true;
    return;
  }
  BelievedBalloon remains;
  remains.id = next_id_++;
  remains.p_W = p_W;
  remains.sigma_m = params_.sigma_floor_m;
  remains.popped = true;
  remains.popped_elsewhere = true;
  balloons_.push_back(remains);
}

int WorldModel::RemainingCount() const {
  return static_cast<int>(
      std::count_if(balloons_.begin(), balloons_.end(),
                    [](const BelievedBalloon& b) { return !b.popped && !b.refuted; }));
}

void WorldModel::KeepPlace(BelievedBalloon& belief, double range_m) const {
  if (!(range_m <= params_.place_within_m)) return;
  if (static_cast<int>(belief.places_W.size()) >= params_.max_places) return;
  const Eigen::Vector2d p_W = belief.p_W.head<2>();
  if (belief.places_W.empty() || (p_W - belief.places_W.back()).norm() >= params_.place_step_m) {
    belief.places_W.push_back(p_W);
  }
}

int WorldModel::PoppedCount() const {
  std::vector<const BelievedBalloon*> counted;
  for (const BelievedBalloon& belief : balloons_) {
    if (!belief.popped) continue;
    const bool seen_before =
        std::any_of(counted.begin(), counted.end(), [&](const BelievedBalloon* other) {
          return BelievedWithin(belief, *other, params_.same_popped_balloon_m);
        });
    if (!seen_before) counted.push_back(&belief);
  }
  return static_cast<int>(counted.size());
}

std::optional<int> WorldModel::NearestInView(
    int min_consecutive, int max_attempts,
    const std::function<bool(const BelievedBalloon&)>& eligible) const {
  std::optional<int> nearest;
  double nearest_m = std::numeric_limits<double>::infinity();
  for (const BelievedBalloon& belief : balloons_) {
    if (!belief.in_view || belief.popped || belief.refuted || belief.attempts >= max_attempts ||
        belief.consecutive_frames < min_consecutive || (eligible && !eligible(belief))) {
      continue;
    }
    if (belief.range_m < nearest_m) {
      nearest = belief.id;
      nearest_m = belief.range_m;
    }
  }
  return nearest;
}

}  // namespace talon::nodes
