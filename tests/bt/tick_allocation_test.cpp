// "The tick path allocates nothing": after the first run, ticking a tree of built-in nodes
// with ports, scripts, pre/post-conditions and a SubTree performs no heap allocation.
// Counts every operator new of the test binary while `g_counting` is set.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "bt_test_support.hpp"

// g++ 12 sees the malloc/free pair below through inlining and warns that free() receives a
// pointer from operator new; here that is the point.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* memory = std::malloc(size == 0 ? 1 : size)) return memory;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  return operator new(size);
}
void operator delete(void* memory) noexcept {
  std::free(memory);
}
void operator delete[](void* memory) noexcept {
  std::free(memory);
}
void operator delete(void* memory, std::size_t) noexcept {
  std::free(memory);
}
void operator delete[](void* memory, std::size_t) noexcept {
  std::free(memory);
}

namespace talon::bt {
namespace {

/// Allocations made by `body`.
template <typename F>
long AllocationsOf(F&& body) {
  g_allocations = 0;
  g_counting = true;
  body();
  g_counting = false;
  return g_allocations.load();
}

class TickAllocationTest : public test::TreeTest {};

TEST_F(TickAllocationTest, SteadyStateTicksAllocateNothing) {
  // Given a tree using the common built-ins, ports from the blackboard and scripts,
  Load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence name="rs">
      <ScriptCondition name="ok" code="battery &gt; 10 &amp;&amp; n &gt;= 0"/>
      <Parallel name="par" success_count="-1" failure_count="1">
        <Sequence name="seq">
          <Script name="bump" code="n += 1; speed := n * 0.5"/>
          <Repeat name="rep" num_cycles="{cycles}">
            <AlwaysSuccess name="s" _skipIf="n &lt; 0" _post="done := done + 1"/>
          </Repeat>
          <Timeout name="to" msec="{limit_ms}">
            <TestAction name="work" script="RUNNING"/>
          </Timeout>
        </Sequence>
        <SubTree ID="Watch" name="watch" level="{battery}"/>
      </Parallel>
    </ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="Watch">
    <Fallback name="fb">
      <ScriptCondition name="low" code="level &lt; 5"/>
      <Sleep name="nap" msec="100000"/>
    </Fallback>
  </BehaviorTree>
</root>)");
  Board().Set("battery", 50.0);
  Board().Set("n", 0);
  Board().Set("done", 0);
  Board().Set("cycles", 1);
  Board().Set("limit_ms", 1000000u);
  // when warmed up for a few ticks (vectors sized, entries typed),
  for (int tick = 0; tick < 5; ++tick)
    ASSERT_EQ(Tick(tick * 0.1), NodeStatus::kRunning);
  // then a hundred more ticks allocate nothing (no observer attached but the recorder's
  // strings, which are detached first).
  tree_->RemoveObserver(recorder_);
  const long allocations = AllocationsOf([&] {
    for (int tick = 5; tick < 105; ++tick)
      tree_->TickOnce(tick * 0.1);
  });
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(tree_->root().status(), NodeStatus::kRunning);
  EXPECT_FALSE(tree_->last_error().has_value());
}

TEST_F(TickAllocationTest, HaltingAndRestartingAllocatesNothing) {
  LoadMain(R"(<ReactiveFallback name="rf">
      <ScriptCondition name="stop" code="stop"/>
      <Sequence name="seq">
        <TestAction name="a1" script="SUCCESS"/>
        <RetryUntilSuccessful name="retry" num_attempts="3">
          <TestAction name="a2" script="RUNNING,RUNNING,FAILURE"/>
        </RetryUntilSuccessful>
      </Sequence>
    </ReactiveFallback>)");
  Board().Set("stop", false);
  for (int tick = 0; tick < 3; ++tick)
    Tick();
  tree_->RemoveObserver(recorder_);
  const long allocations = AllocationsOf([&] {
    for (int round = 0; round < 20; ++round) {
      Board().Find("stop")->Set(round % 2 == 0);  // halts and restarts the sequence
      tree_->TickOnce(0.0);
    }
  });
  EXPECT_EQ(allocations, 0);
}

TEST_F(TickAllocationTest, TheCounterSeesAllocations) {
  // The other tests can fail: a vector of a hundred ints is one allocation.
  EXPECT_GE(AllocationsOf([] { std::vector<int> numbers(100); }), 1);
}

TEST_F(TickAllocationTest, SwitchOnLongStringCasesAllocatesNothing) {
  // Given mode names longer than the short-string buffer,
  LoadMain(R"(<Switch3 name="sw" variable="{mode}" case_1="search_pattern_lawnmower"
                  case_2="approach_balloon_visual" case_3="{third_case_from_blackboard}">
      <TestAction name="search" script="RUNNING"/>
      <TestAction name="approach" script="RUNNING"/>
      <TestAction name="third" script="RUNNING"/>
      <TestAction name="idle" script="RUNNING"/>
    </Switch3>)");
  Board().Set("mode", std::string("approach_balloon_visual"));
  Board().Set("third_case_from_blackboard", std::string("return_to_launch_point"));
  for (int tick = 0; tick < 3; ++tick)
    ASSERT_EQ(Tick(), NodeStatus::kRunning);
  tree_->RemoveObserver(recorder_);
  // when ticked, then comparing the cases allocates nothing.
  const long allocations = AllocationsOf([&] {
    for (int tick = 0; tick < 10; ++tick)
      tree_->TickOnce(0.0);
  });
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(Node("approach").status(), NodeStatus::kRunning);
}

TEST_F(TickAllocationTest, TimeoutsFiringAllocateNothing) {
  // Given a Timeout that fires every 100 ms of mission time and restarts,
  LoadMain(R"(<KeepRunningUntilFailure name="loop">
      <ForceSuccess name="fs">
        <Timeout name="to" msec="100"><TestAction name="slow" script="RUNNING"/></Timeout>
      </ForceSuccess>
    </KeepRunningUntilFailure>)");
  for (int tick = 0; tick < 5; ++tick)
    ASSERT_EQ(Tick(tick * 0.0625), NodeStatus::kRunning);
  tree_->RemoveObserver(recorder_);
  // when it fires ten more times, then no allocation happened.
  const long allocations = AllocationsOf([&] {
    for (int tick = 5; tick < 45; ++tick)
      tree_->TickOnce(tick * 0.0625);
  });
  EXPECT_EQ(allocations, 0);
}

TEST_F(TickAllocationTest, SetBlackboardOfLongStringsAllocatesNothing) {
  // Given SetBlackboard writing a long literal and copying a long entry, every tick,
  LoadMain(R"(<Sequence name="seq">
      <SetBlackboard name="set" value="return_to_launch_point" output_key="mode"/>
      <SetBlackboard name="copy" value="{mode}" output_key="{previous_mode}"/>
      <TestAction name="wait" script="RUNNING"/>
    </Sequence>)");
  for (int tick = 0; tick < 3; ++tick) {
    ASSERT_EQ(Tick(), NodeStatus::kRunning);
    tree_->Halt();  // so the Sequence runs the two writes again on every tick
  }
  tree_->RemoveObserver(recorder_);
  // when ticked again, then the entries' string buffers are reused: no allocation.
  const long allocations = AllocationsOf([&] {
    for (int tick = 0; tick < 10; ++tick) {
      tree_->TickOnce(0.0);
      tree_->Halt();
    }
  });
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(Board().Get<std::string>("previous_mode"), "return_to_launch_point");
}

TEST_F(TickAllocationTest, ScriptsComparingLongStringsAllocateNothing) {
  // Given conditions comparing a long string entry with a long literal,
  LoadMain(R"(<ReactiveSequence name="rs">
      <ScriptCondition name="is_approach" code="mode == 'approach_balloon_visual'"/>
      <Precondition name="pre" if="mode != 'return_to_launch_point'">
        <TestAction name="work" script="RUNNING" _skipIf="mode == 'search_pattern_lawnmower'"/>
      </Precondition>
    </ReactiveSequence>)");
  Board().Set("mode", std::string("approach_balloon_visual"));
  for (int tick = 0; tick < 3; ++tick)
    ASSERT_EQ(Tick(), NodeStatus::kRunning);
  tree_->RemoveObserver(recorder_);
  // when ticked, then evaluating them allocates nothing.
  const long allocations = AllocationsOf([&] {
    for (int tick = 0; tick < 10; ++tick)
      tree_->TickOnce(0.0);
  });
  EXPECT_EQ(allocations, 0);
}

TEST_F(TickAllocationTest, EveryBuiltInNodeRunningToCompletionEachTickAllocatesNothing) {
  // Given a loop whose body uses every built-in node type and finishes within each tick,
  Load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <KeepRunningUntilFailure name="loop">
      <Sequence name="body">
        <SequenceWithMemory name="swm"><AlwaysSuccess name="s1"/></SequenceWithMemory>
        <IfThenElse name="ite">
          <ScriptCondition name="pos" code="n &gt;= 0"/>
          <AlwaysSuccess name="s2"/>
          <AlwaysFailure name="f1"/>
        </IfThenElse>
        <WhileDoElse name="wde">
          <TestCondition name="tc" script="SUCCESS"/>
          <AlwaysSuccess name="s3"/>
        </WhileDoElse>
        <Switch2 name="sw" variable="{mode}" case_1="a" case_2="b">
          <AlwaysFailure name="fa"/><AlwaysSuccess name="sb"/><AlwaysFailure name="fd"/>
        </Switch2>
        <RunOnce name="once"><AlwaysSuccess name="s4"/></RunOnce>
        <Precondition name="pre" if="n &gt;= 0"><AlwaysSuccess name="s5"/></Precondition>
        <Delay name="d" delay_msec="0"><AlwaysSuccess name="s6"/></Delay>
        <Timeout name="to" msec="1000"><AlwaysSuccess name="s7"/></Timeout>
        <ParallelAll name="pall"><AlwaysSuccess name="s8"/><AlwaysSuccess name="s9"/></ParallelAll>
        <Parallel name="par"><AlwaysSuccess name="s10"/><AlwaysSuccess name="s11"/></Parallel>
        <Fallback name="fb"><AlwaysFailure name="f2"/><AlwaysSuccess name="s12"/></Fallback>
        <ReactiveFallback name="rf"><AlwaysFailure name="f3"/><AlwaysSuccess name="s13"/></ReactiveFallback>
        <ReactiveSequence name="rs"><AlwaysSuccess name="s14"/><TestAction name="t1"/></ReactiveSequence>
        <Inverter name="inv"><AlwaysFailure name="f4"/></Inverter>
        <ForceSuccess name="fs"><AlwaysFailure name="f5"/></ForceSuccess>
        <Fallback name="fb2"><ForceFailure name="ff"><AlwaysSuccess name="s15"/></ForceFailure><AlwaysSuccess name="s16"/></Fallback>
        <RetryUntilSuccessful name="retry" num_attempts="2"><AlwaysSuccess name="s17"/></RetryUntilSuccessful>
        <Repeat name="rep" num_cycles="1"><AlwaysSuccess name="s18"/></Repeat>
        <SubTree ID="Count" name="count" _autoremap="true"/>
        <SetBlackboard name="set" value="x" output_key="tmp"/>
        <UnsetBlackboard name="unset" key="tmp"/>
        <Sleep name="nap" msec="0"/>
      </Sequence>
    </KeepRunningUntilFailure>
  </BehaviorTree>
  <BehaviorTree ID="Count"><Script name="inc" code="n += 1" _post="last := n"/></BehaviorTree>
</root>)");
  Board().Set("n", 0);
  Board().Set("mode", std::string("b"));
  for (int tick = 0; tick < 5; ++tick)
    ASSERT_EQ(Tick(), NodeStatus::kRunning);
  tree_->RemoveObserver(recorder_);
  // when fifty more runs happen, then none allocates.
  const long allocations = AllocationsOf([&] {
    for (int tick = 0; tick < 50; ++tick)
      tree_->TickOnce(0.0);
  });
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(Board().Get<std::int64_t>("n"), 55);
  EXPECT_FALSE(tree_->last_error().has_value());
}

}  // namespace
}  // namespace talon::bt
