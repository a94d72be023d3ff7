#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

#include "tools/campaign/campaign_worker.hpp"

namespace talon::tools {

/// Starts `argv` (argv[0] the executable's path) as a child process with posix_spawn, its
/// stdout discarded (a worker reports through its result file) and stderr shared with ours.
/// Returns its pid; throws CampaignError saying why it could not start.
pid_t SpawnChild(const std::vector<std::string>& argv);

/// Waits for one of our children to end and says which and how. Throws CampaignError when
/// there is none to wait for.
struct EndedChild {
  pid_t pid = 0;
  WorkerExit exit;
};
EndedChild WaitForAnyChild();

}  // namespace talon::tools
