#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

namespace talon::nodes {

/// One balloon the UAV believes in, built from the tracker's confirmed tracks.
struct BelievedBalloon {
  int id = 0;  ///< Unique within the world model, never reused; what trees call a target.
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< Estimated centre.
  double sigma_m = 1.0;  ///< One standard deviation of the estimate, each axis.
  double first_seen_s = 0.0;
  double last_seen_s = 0.0;
  int sightings = 0;  ///< Frames in which a confirmed track was fused into it.
  /// Where it has been believed, horizontally, when seen from close in (WorldModel::Params::
  /// place_within_m): its first such place, then each place it moved to place_step_m from
  /// the last kept, up to max_places. A track that slides off its balloon drags the belief
  /// away; these remember where it was.
  std::vector<Eigen::Vector2d> places_W;
  /// Frames in a row, up to the latest, in which it was seen; 0 when the latest missed it.
  int consecutive_frames = 0;
  std::int64_t track_id = -1;  ///< The tracker's track last fused into it.
  /// In the latest frame: pixel box centre, range from the camera and the track's id.
  bool in_view = false;
  Eigen::Vector2d pixel_px = Eigen::Vector2d::Zero();
  double box_width_px = 0.0;
  double range_m = 0.0;
  /// Clutter, not a balloon: the depth camera refuted its track (WorldModel::Params::
  /// refuted_after), and no agreeing depth reading has been fused into it since. Never
  /// engaged, no pole is kept for it.
  bool refuted = false;
  /// Its place has been checked: a depth reading agreed with its size, or sightings from
  /// places far enough apart triangulated it where its size says (WorldModel::Params::
  /// parallax_agree_ratio). A far sighting of clutter can pass for a balloon until then.
  bool verified = false;
  int attempts = 0;  ///< Approaches flown at it.
  /// The least horizontal distance the vehicle has come to it (WorldModel::NoteVehicleAt):
  /// close enough, a balloon refuted since may have been popped unseen, its pole left bare.
  double closest_approach_m = std::numeric_limits<double>::infinity();
  bool popped = false;  ///< Believed popped (MarkPopped), so never chased again.
  /// Believed popped because the team said so, not from this UAV's own attempt: it is not
  /// reported back (the report's estimate would differ and count the balloon twice).
  bool popped_elsewhere = false;
};

}  // namespace talon::nodes
