#pragma once

namespace talon::sim {

/// The team's radio: every message is delivered latency_s (plus up to jitter_s, uniformly)
/// after it is sent, or lost with probability loss. Scenario element <comms>.
struct CommsSpec {
  double latency_s = 0.05;
  double jitter_s = 0.0;
  double loss = 0.0;
};

}  // namespace talon::sim
