#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "nodes/world_model/believed_balloon.hpp"
#include "perception/localisation/balloon_estimate.hpp"
#include "perception/localisation/ray_triangulation.hpp"

namespace talon::nodes {

/// The balloons a UAV believes in. Each frame's confirmed estimates are fused into the
/// belief that already holds their track, else into the nearest belief within a gate (a track
/// lost and found again, or seen from elsewhere), else become a new belief. Estimates are
/// fused by inverse variance, with a floor on the variance because the balloon sways on its
/// pole: averaging cannot place it better than its sway.
class WorldModel {
 public:
  struct Params {
    /// A new sighting joins a belief within gate_m + 3 sigma of it.
    double gate_m = 1.5;
    /// Balloons sway by a few decimetres: the floor on a belief's standard deviation.
    double sigma_floor_m = 0.15;
    /// A sighting this close to a believed-popped balloon is taken as that balloon's remains
    /// (or a missed pop not yet known), not a new balloon.
    double popped_gate_m = 1.0;
    /// Estimates further than this are ignored: a balloon of a few pixels gives a range
    /// too poor to fly to, and a distractor far off looks like one.
    double max_range_m = 14.0;
    /// Two beliefs closer than this are one balloon seen by two tracks (far sightings put
    /// one balloon a metre or two apart). Below the spacing balloons stand at in the arena.
    double merge_distance_m = 1.5;
    /// A balloon a teammate popped is the belief within this of where it says: wider than
    /// the merge distance, as two UAVs' estimates of one balloon differ more than one's.
    double team_popped_gate_m = 2.5;
    /// Two popped beliefs are one balloon, counted once, when any place either was believed
    /// at (BelievedBalloon::places_W, or where it is now) lies closer than this to any of the
    /// other's, horizontally, not necessarily at the same time: a track that
    /// slid off its balloon as the vehicle passed left a belief a metre or two beside it,
    /// believed popped when the look back found nothing there, while a fresh belief of the
    /// balloon itself was popped next. Below the spacing balloons stand at.
    double same_popped_balloon_m = 2.0;
    /// A belief's place is kept from sightings at no more than this range: from further, the
    /// range's error and the sway bring two balloons 3 m apart within
    /// same_popped_balloon_m of each other, and both would count as one ...
    double place_within_m = 3.0;
    /// ... each time it has moved this far from the last one kept ...
    double place_step_m = 0.25;
    /// ... up to this many places (at most 1024), the earliest: a slid belief's places from
    /// before the slide are the ones that tell, and the count compares every pair of places.
    int max_places = 64;
    /// A track is clutter's once its depth refutations outnumber its depth-agreeing frames by
    /// this many: a few frames, so that one misregistered depth image is not enough, and the
    /// clutter is known well before a course change comes within range of it.
    int refuted_after = 3;
    /// Parallax: a track seen from places whose rays span at least this angle is
    /// triangulated ...
    double parallax_min_span_deg = 4.0;
    /// ... and when that puts it further than this many times its size-based range, each
    /// sighting refutes it as the depth camera would: a large thing far off (green clutter
    /// beyond the depth camera's reach), not a balloon near. Balloons triangulate within a
    /// fifth of their size-based range at that span (their sway and the pose's noise);
    /// clutter taken for one is two to three times further than it looks.
    double parallax_refute_ratio = 1.6;
    /// ... and within this ratio of it either way, each sighting verifies it: the belief is
    /// a balloon where its size says (BelievedBalloon::verified).
    double parallax_agree_ratio = 1.25;
    /// A track's rays are forgotten once it has not been seen for this long.
    double parallax_forget_after_s = 10.0;
    /// Where a refuted track really was (its rays' point, or the depth camera's surface) is
    /// kept as clutter: a later track whose ray passes within this of it (or within
    /// clutter_ray_fraction of its distance, if more), with the clutter further along than
    /// the track's own range by more than parallax_refute_ratio - 1, is that clutter seen
    /// again from elsewhere (its ghost lands in a new place each time), refuted frame by
    /// frame as the first was.
    double clutter_ray_tolerance_m = 1.0;
    double clutter_ray_fraction = 0.04;
  };

  WorldModel() : WorldModel(Params{}) {}
  explicit WorldModel(const Params& params);

  /// Fuses one frame's estimates (p_WT already in world), taken at time_s. Unconfirmed
  /// estimates only refresh a belief that already holds their track. Estimates the depth
  /// camera refuted (depth_refuted) are never fused nor give a belief: they count against
  /// their track, and a track refuted refuted_after times (net of agreeing depth readings)
  /// is clutter's: its belief is refuted (BelievedBalloon::refuted) and its later sightings
  /// are dropped. Each track's sightings, at any range, are also triangulated
  /// (perception::RayTriangulation); a track that triangulates parallax_refute_ratio times
  /// further than its size says is refuted the same way.
  void Update(const std::vector<perception::BalloonEstimate>& estimates, double time_s);

  /// The vehicle is at p_W_vehicle: each belief's closest_approach_m takes it in.
  void NoteVehicleAt(const Eigen::Vector3d& p_W_vehicle);

  /// The camera has stopped (a dropout, a stalled driver): nothing is in view until a frame
  /// says so again. Beliefs are otherwise untouched.
  void LoseSight();

  /// Another UAV popped the balloon at p_W: the nearest belief within team_popped_gate_m is
  /// believed popped, or, when this UAV never saw it, a popped belief is added there (so it
  /// counts among the balloons down and its remains are not chased). Idempotent.
  void MarkPoppedElsewhere(const Eigen::Vector3d& p_W);

  const std::vector<BelievedBalloon>& balloons() const { return balloons_; }
  /// The belief with that id; an id merged into another (MergeDuplicates) finds the one
  /// that absorbed it, so a tree's target survives the merge.
  const BelievedBalloon* Find(int id) const;
  BelievedBalloon* Find(int id);
  /// Beliefs not believed popped nor refuted.
  int RemainingCount() const;
  /// Balloons believed popped: popped beliefs, those whose places came within
  /// same_popped_balloon_m of a popped belief already counted (in belief order) not counted
  /// again.
  int PoppedCount() const;
  /// Where this UAV believes it popped balloons (not those the team told it of), and where
  /// it believes balloons still stand: what it tells the team.
  std::vector<Eigen::Vector3d> PoppedHere_W() const;
  std::vector<Eigen::Vector3d> Standing_W() const;
  /// A belief within within_m of p_W.
  bool Knows(const Eigen::Vector3d& p_W, double within_m) const;
  /// The nearest in-view belief not popped nor refuted, with fewer than max_attempts approaches and
  /// at least min_consecutive frames in a row; nullopt when none. eligible, when given, rules out
  /// more (another UAV's claim).
  std::optional<int> NearestInView(
      int min_consecutive, int max_attempts,
      const std::function<bool(const BelievedBalloon&)>& eligible = {}) const;
  const Params& params() const { return params_; }
  /// Where refuted tracks' clutter stands (see Params::clutter_ray_tolerance_m).
  const std::vector<Eigen::Vector3d>& clutter_W() const { return clutter_W_; }

 private:
  BelievedBalloon* Associate(const perception::BalloonEstimate& estimate);
  /// Appends the belief's present place to its places_W when seen from range_m no further
  /// than place_within_m (place_step_m, max_places).
  void KeepPlace(BelievedBalloon& belief, double range_m) const;
  /// Counts the estimate's depth verdict against its track; true when the estimate is
  /// clutter's (refuted now, or of a track refuted refuted_after times net of agreeing
  /// readings), and marks the belief holding such a track refuted.
  bool IsClutter(const perception::BalloonEstimate& estimate, bool refuted_by_parallax);
  enum class ParallaxVerdict { kUnknown, kAgrees, kRefutes };
  /// Adds the estimate's ray to its track's bundle and compares where the bundle puts the
  /// track with the estimate's size-based range (parallax_agree_ratio, parallax_refute_ratio).
  ParallaxVerdict Parallax(const perception::BalloonEstimate& estimate, double time_s);
  /// Whether the estimate's ray runs through known clutter beyond it.
  bool OnAClutterRay(const perception::BalloonEstimate& estimate) const;
  /// Keeps where the estimate's track, just refuted, really is, when that is known.
  void RememberClutter(const perception::BalloonEstimate& estimate);
  void MergeDuplicates();
  void Fuse(BelievedBalloon& belief, const perception::BalloonEstimate& estimate,
            double time_s) const;

  Params params_;
  std::vector<BelievedBalloon> balloons_;
  /// Per track: depth refutations less agreeing readings, for tracks refuted at least once.
  std::map<std::int64_t, int> track_refutations_;
  struct TrackRays {
    perception::RayTriangulation rays;
    double last_seen_s = 0.0;
    double last_vision_range_m = 0.0;
  };
  std::map<std::int64_t, TrackRays> track_rays_;
  std::vector<Eigen::Vector3d> clutter_W_;
  /// (merged id, absorbing id), in merge order.
  std::vector<std::pair<int, int>> merged_into_;
  int next_id_ = 1;
};

}  // namespace talon::nodes
