#pragma once

#include <cstdint>
#include <string>

#include "bt/core/condition_node.hpp"
#include "bt/core/node_factory.hpp"
#include "bt/core/ports.hpp"
#include "bt/core/stateful_action_node.hpp"
#include "bt/core/sync_action_node.hpp"

namespace talon::bench {

/// The 3-vector of the benchmark's Vec3 ports.
struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

/// Counters the leaves bump, read back as checksums so no work is optimised away.
struct Counters {
  std::int64_t ticks = 0;
  std::int64_t halts = 0;
  std::int64_t checksum = 0;
};
Counters& GlobalCounters();

/// Registers the benchmark leaves of tests/bench/bt/trees/README.md.
void RegisterBenchLeaves(bt::NodeFactory& factory);

}  // namespace talon::bench

template <>
struct talon::bt::TextConversion<talon::bench::Vec3> {
  static constexpr std::string_view kName = "Vec3";
  static bool Parse(std::string_view text, talon::bench::Vec3& out, std::string& error);
  static std::string Format(const talon::bench::Vec3& value);
};
