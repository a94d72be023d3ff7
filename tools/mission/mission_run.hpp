#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "nodes/mission/mission_runtime.hpp"
#include "sim/scenario.hpp"
#include "tools/mission/frame_keeper.hpp"
#include "tools/mission/mission_config.hpp"
#include "tools/mission/mission_summary.hpp"

namespace talon::tools {

/// Bad input found before take-off: a tree that does not load, a scenario that does not
/// validate, an output that cannot be written. The message is ready for the user.
class MissionSetupError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One simulated mission: which tree on which scenario, and what to write.
struct MissionRunRequest {
  std::string tree_path;
  std::string scenario_path;
  std::optional<std::uint64_t> seed;
  std::string trace_path;    ///< JSON-lines trace of ticks and world snapshots; empty: none.
  std::string summary_path;  ///< Summary JSON; empty: none.
  std::string video_path;    ///< Forward-camera video (MP4); empty: none.
  /// With a trace and frames.base_hz > 0: the forward camera's frames and what perception
  /// made of them, in the sidecar beside the trace (frames::SidecarPathFor), up to
  /// frames_max_bytes.
  FrameKeeperParams frames;
  std::int64_t frames_max_bytes = 25'000'000;
  bool realtime = false;           ///< Pace the simulation to the wall clock.
  double snapshot_period_s = 0.2;  ///< World snapshots in the trace, in mission time.
  /// What the team is told: the balloons' colours and count (never read from the scenario),
  /// and the mission's tunables (its runtime, with its world_model and the colours' detector).
  MissionConfig mission;
  /// Called about once per mission second (progress lines).
  std::function<void(double time_s, int popped, int total)> on_progress;
};

/// Flies the request's tree on its scenario until the tree finishes, the UAV crashes or the
/// scenario's time limit, and scores it against the simulator's truth. Writes the trace,
/// summary and video when asked. Throws MissionSetupError before take-off on bad input.
MissionSummary RunMission(const MissionRunRequest& request);

/// The same on a scenario already loaded (scenario tests build theirs in code).
MissionSummary RunMission(const MissionRunRequest& request, const sim::Scenario& scenario);

}  // namespace talon::tools
