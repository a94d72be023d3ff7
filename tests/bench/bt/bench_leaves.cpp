#include "bench_leaves.hpp"

#include <benchmark/benchmark.h>

namespace talon::bench {

Counters& GlobalCounters() {
  static Counters counters;
  return counters;
}

namespace {

using bt::Input;
using bt::NodeConfig;
using bt::NodeStatus;
using bt::Output;
using bt::PortList;

class SuccessAction : public bt::SyncActionNode {
 public:
  SuccessAction(std::string name, const NodeConfig& config)
      : SyncActionNode(std::move(name), config) {}

 private:
  NodeStatus OnTick() override {
    ++GlobalCounters().ticks;
    return NodeStatus::kSuccess;
  }
};

class CheckCondition : public bt::ConditionNode {
 public:
  CheckCondition(std::string name, const NodeConfig& config)
      : ConditionNode(std::move(name), config) {}

 private:
  bool Check() override {
    ++GlobalCounters().ticks;
    return true;
  }
};

class FailCondition : public bt::ConditionNode {
 public:
  FailCondition(std::string name, const NodeConfig& config)
      : ConditionNode(std::move(name), config) {}

 private:
  bool Check() override {
    ++GlobalCounters().ticks;
    return false;
  }
};

class RunningAction : public bt::StatefulActionNode {
 public:
  RunningAction(std::string name, const NodeConfig& config)
      : StatefulActionNode(std::move(name), config) {}

 private:
  NodeStatus OnStart() override {
    ++GlobalCounters().ticks;
    return NodeStatus::kRunning;
  }
  NodeStatus OnRunning() override {
    ++GlobalCounters().ticks;
    return NodeStatus::kRunning;
  }
  void OnHalted() override { ++GlobalCounters().halts; }
};

class PortWriter : public bt::SyncActionNode {
 public:
  static constexpr std::string_view kOut = "out";
  static PortList Ports() { return {bt::OutputPort<int>(kOut, "a counter")}; }
  PortWriter(std::string name, const NodeConfig& config)
      : SyncActionNode(std::move(name), config), out_(config, kOut) {}

 private:
  NodeStatus OnTick() override {
    out_.Set(++own_counter_);
    return NodeStatus::kSuccess;
  }
  Output<int> out_;
  int own_counter_ = 0;
};

class PortReader : public bt::SyncActionNode {
 public:
  static constexpr std::string_view kIn = "in";
  static PortList Ports() { return {bt::InputPort<int>(kIn, "added to the checksum")}; }
  PortReader(std::string name, const NodeConfig& config)
      : SyncActionNode(std::move(name), config), in_(config, kIn) {}

 private:
  NodeStatus OnTick() override {
    const std::optional<int> value = in_.TryGet();
    if (!value) return NodeStatus::kFailure;
    GlobalCounters().checksum += *value;
    return NodeStatus::kSuccess;
  }
  Input<int> in_;
};

constexpr int kRepetitions = 1000;

class BBSetInt : public bt::SyncActionNode {
 public:
  static constexpr std::string_view kOut = "out";
  static PortList Ports() { return {bt::OutputPort<int>(kOut, "written 1000 times")}; }
  BBSetInt(std::string name, const NodeConfig& config)
      : SyncActionNode(std::move(name), config), out_(config, kOut) {}

 private:
  NodeStatus OnTick() override {
    for (int i = 0; i < kRepetitions; ++i) {
      out_.Set(i);
      // Every write must reach the blackboard: without this the compiler may keep only the
      // last of the 1000.
      benchmark::ClobberMemory();
    }
    return NodeStatus::kSuccess;
  }
  Output<int> out_;
};

class BBGetInt : public bt::SyncActionNode {
 public:
  static constexpr std::string_view kIn = "in";
  static PortList Ports() { return {bt::InputPort<int>(kIn, "read 1000 times")}; }
  BBGetInt(std::string name, const NodeConfig& config)
      : SyncActionNode(std::move(name), config), in_(config, kIn) {}

 private:
  NodeStatus OnTick() override {
    std::int64_t sum = 0;
    for (int i = 0; i < kRepetitions; ++i) {
      int value = in_.Get();
      // Each read is a read: a literal port's value would otherwise be lifted out of the
      // loop (the disassembly showed only an add per iteration).
      benchmark::DoNotOptimize(value);
      benchmark::ClobberMemory();
      sum += value;
    }
    GlobalCounters().checksum += sum;
    return NodeStatus::kSuccess;
  }
  Input<int> in_;
};

class BBSetVec3 : public bt::SyncActionNode {
 public:
  static constexpr std::string_view kOut = "out";
  static PortList Ports() { return {bt::OutputPort<Vec3>(kOut, "written 1000 times")}; }
  BBSetVec3(std::string name, const NodeConfig& config)
      : SyncActionNode(std::move(name), config), out_(config, kOut) {}

 private:
  NodeStatus OnTick() override {
    for (int i = 0; i < kRepetitions; ++i) {
      const double v = i;
      out_.Set(Vec3{v, v, v});
      benchmark::ClobberMemory();
    }
    return NodeStatus::kSuccess;
  }
  Output<Vec3> out_;
};

class BBGetVec3 : public bt::SyncActionNode {
 public:
  static constexpr std::string_view kIn = "in";
  static PortList Ports() { return {bt::InputPort<Vec3>(kIn, "read 1000 times")}; }
  BBGetVec3(std::string name, const NodeConfig& config)
      : SyncActionNode(std::move(name), config), in_(config, kIn) {}

 private:
  NodeStatus OnTick() override {
    double sum = 0.0;
    for (int i = 0; i < kRepetitions; ++i) {
      Vec3 value = in_.Get();
      benchmark::DoNotOptimize(value);
      benchmark::ClobberMemory();
      sum += value.y;
    }
    GlobalCounters().checksum += static_cast<std::int64_t>(sum);
    return NodeStatus::kSuccess;
  }
  Input<Vec3> in_;
};

}  // namespace

void RegisterBenchLeaves(bt::NodeFactory& factory) {
  factory.Register<BBGetInt>("BBGetInt");
  factory.Register<BBGetVec3>("BBGetVec3");
  factory.Register<BBSetInt>("BBSetInt");
  factory.Register<BBSetVec3>("BBSetVec3");
  factory.Register<CheckCondition>("CheckCondition");
  factory.Register<FailCondition>("FailCondition");
  factory.Register<PortReader>("PortReader");
  factory.Register<PortWriter>("PortWriter");
  factory.Register<RunningAction>("RunningAction");
  factory.Register<SuccessAction>("SuccessAction");
}

}  // namespace talon::bench

bool talon::bt::TextConversion<talon::bench::Vec3>::Parse(std::string_view text,
                                                          talon::bench::Vec3& out,
                                                          std::string& error) {
  const std::vector<std::string_view> parts = detail::SplitSemicolons(text);
  if (parts.size() != 3) {
    error = "'" + std::string(text) + "' is not a Vec3 (expected x;y;z)";
    return false;
  }
  return detail::ParseDouble(parts[0], out.x, error) &&
         detail::ParseDouble(parts[1], out.y, error) && detail::ParseDouble(parts[2], out.z, error);
}

std::string talon::bt::TextConversion<talon::bench::Vec3>::Format(const talon::bench::Vec3& v) {
  return detail::FormatDouble(v.x) + ";" + detail::FormatDouble(v.y) + ";" +
         detail::FormatDouble(v.z);
}
