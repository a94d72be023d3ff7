#include "sim/sim_event.hpp"

namespace talon::sim {

std::string_view SimEvent::KindName(Kind kind) {
  switch (kind) {
    case Kind::kPop:
      return "pop";
    case Kind::kCrash:
      return "crash";
    case Kind::kNetContact:
      return "net_contact";
    case Kind::kUavFailure:
      return "uav_failure";
    case Kind::kSpikeMiss:
      return "spike_miss";
  }
  return "unknown";
}

std::string_view SimEvent::CauseName(Cause cause) {
  switch (cause) {
    case Cause::kNone:
      return "none";
    case Cause::kBalloon:
      return "balloon";
    case Cause::kPole:
      return "pole";
    case Cause::kNet:
      return "net";
    case Cause::kGround:
      return "ground";
    case Cause::kUav:
      return "uav";
  }
  return "unknown";
}

}  // namespace talon::sim
