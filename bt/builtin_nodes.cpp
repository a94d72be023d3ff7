#include "bt/builtin_nodes.hpp"

#include "bt/actions/always_failure.hpp"
#include "bt/actions/always_success.hpp"
#include "bt/actions/script_action.hpp"
#include "bt/actions/script_condition.hpp"
#include "bt/actions/set_blackboard.hpp"
#include "bt/actions/sleep.hpp"
#include "bt/actions/test_action.hpp"
#include "bt/actions/test_condition.hpp"
#include "bt/actions/unset_blackboard.hpp"
#include "bt/controls/fallback.hpp"
#include "bt/controls/if_then_else.hpp"
#include "bt/controls/parallel.hpp"
#include "bt/controls/parallel_all.hpp"
#include "bt/controls/reactive_fallback.hpp"
#include "bt/controls/reactive_sequence.hpp"
#include "bt/controls/sequence.hpp"
#include "bt/controls/sequence_with_memory.hpp"
#include "bt/controls/switch_node.hpp"
#include "bt/controls/while_do_else.hpp"
#include "bt/core/node_factory.hpp"
#include "bt/decorators/delay.hpp"
#include "bt/decorators/force_failure.hpp"
#include "bt/decorators/force_success.hpp"
#include "bt/decorators/inverter.hpp"
#include "bt/decorators/keep_running_until_failure.hpp"
#include "bt/decorators/precondition.hpp"
#include "bt/decorators/repeat.hpp"
#include "bt/decorators/retry_until_successful.hpp"
#include "bt/decorators/run_once.hpp"
#include "bt/decorators/subtree_node.hpp"
#include "bt/decorators/timeout.hpp"

namespace talon::bt {

void RegisterBuiltinNodes(NodeFactory& factory) {
  // One line per type, sorted: the catalogue of what a tree may use.
  factory.Register<AlwaysFailure>("AlwaysFailure");
  factory.Register<AlwaysSuccess>("AlwaysSuccess");
  factory.Register<Delay>("Delay");
  factory.Register<Fallback>("Fallback");
  factory.Register<ForceFailure>("ForceFailure");
  factory.Register<ForceSuccess>("ForceSuccess");
  factory.Register<IfThenElse>("IfThenElse");
  factory.Register<Inverter>("Inverter");
  factory.Register<KeepRunningUntilFailure>("KeepRunningUntilFailure");
  factory.Register<Parallel>("Parallel");
  factory.Register<ParallelAll>("ParallelAll");
  factory.Register<Precondition>("Precondition");
  factory.Register<ReactiveFallback>("ReactiveFallback");
  factory.Register<ReactiveSequence>("ReactiveSequence");
  factory.Register<Repeat>("Repeat");
  factory.Register<RetryUntilSuccessful>("RetryUntilSuccessful");
  factory.Register<RunOnce>("RunOnce");
  factory.Register<ScriptAction>("Script");
  factory.Register<ScriptCondition>("ScriptCondition");
  factory.Register<Sequence>("Sequence");
  factory.Register<SequenceWithMemory>("SequenceWithMemory");
  factory.Register<SetBlackboard>("SetBlackboard");
  factory.Register<Sleep>("Sleep");
  factory.Register<SubTreeNode>("SubTree");
  factory.Register<SwitchNode<2>>("Switch2");
  factory.Register<SwitchNode<3>>("Switch3");
  factory.Register<SwitchNode<4>>("Switch4");
  factory.Register<SwitchNode<5>>("Switch5");
  factory.Register<SwitchNode<6>>("Switch6");
  factory.Register<TestAction>("TestAction");
  factory.Register<TestCondition>("TestCondition");
  factory.Register<Timeout>("Timeout");
  factory.Register<UnsetBlackboard>("UnsetBlackboard");
  factory.Register<WhileDoElse>("WhileDoElse");
}

}  // namespace talon::bt
