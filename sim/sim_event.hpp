#pragma once

#include <string_view>

namespace talon::sim {

/// Something that happened in the world at one instant: a pop, a crash, a net contact, a
/// failure. Balloon and UAV indices are -1 where they do not apply.
struct SimEvent {
  enum class Kind { kPop, kCrash, kNetContact, kUavFailure, kSpikeMiss };
  /// What a crashed UAV hit.
  enum class Cause { kNone, kBalloon, kPole, kNet, kGround, kUav };

  double time_s = 0.0;
  Kind kind = Kind::kPop;
  Cause cause = Cause::kNone;
  int uav_index = -1;
  /// The balloon's id (BalloonSpec::id) for a pop, a spike miss, or a balloon or pole crash.
  int balloon_id = -1;
  /// The other UAV of a UAV-UAV crash.
  int other_uav_index = -1;

  static std::string_view KindName(Kind kind);
  static std::string_view CauseName(Cause cause);
};

}  // namespace talon::sim
