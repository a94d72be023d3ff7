#pragma once

#include <sys/types.h>

#include <functional>

#include "tools/campaign/campaign_worker.hpp"

namespace talon::tools {

/// Runs `body` in a child process of its own (fork) and returns the child's pid at once; the
/// child exits with body's return value (3 when it throws), its stdout discarded, its stderr
/// ours. Fork, not exec: `talon campaign` (libexec/talon-heavy) takes about 0.19 s to start (it
/// loads some 250 shared libraries through OpenCV), 8 % of a short mission, while a fork of the
/// small, single-threaded campaign costs milliseconds and shares the loaded code. The caller must
/// have no other threads. Throws CampaignError when the child cannot be made.
pid_t ForkChild(const std::function<int()>& body);

/// Waits for one of our children to end and says which and how. Throws CampaignError when
/// there is none to wait for.
struct EndedChild {
  pid_t pid = 0;
  WorkerExit exit;
};
EndedChild WaitForAnyChild();

}  // namespace talon::tools
