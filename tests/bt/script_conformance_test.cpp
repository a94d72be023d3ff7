// The scripts of ../shared/conformance trees (copied here as strings), run against scopes
// built as the tree builds them, with the blackboard values and kinds BT.CPP 4.10 recorded.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "bt/script/script.hpp"

namespace talon::bt {
namespace {

const ScriptEnums kNoEnums;

Script Compile(std::string_view code, Blackboard& scope) {
  return Script::Compile(code, scope, kNoEnums);
}

::testing::AssertionResult HoldsInteger(const Blackboard& board, std::string_view key,
                                        std::int64_t expected) {
  const Entry* entry = board.Find(key);
  if (entry == nullptr || !entry->has_value()) {
    return ::testing::AssertionFailure() << key << " is missing";
  }
  const std::int64_t* value = entry->value().TryGet<std::int64_t>();
  if (value == nullptr) {
    return ::testing::AssertionFailure()
           << key << " = " << entry->value().ToText() << " is not an integer";
  }
  if (*value != expected) return ::testing::AssertionFailure() << key << " = " << *value;
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult HoldsDouble(const Blackboard& board, std::string_view key,
                                       double expected) {
  const Entry* entry = board.Find(key);
  if (entry == nullptr || !entry->has_value()) {
    return ::testing::AssertionFailure() << key << " is missing";
  }
  const double* value = entry->value().TryGet<double>();
  if (value == nullptr) {
    return ::testing::AssertionFailure()
           << key << " = " << entry->value().ToText() << " is not a double";
  }
  if (*value != expected) return ::testing::AssertionFailure() << key << " = " << *value;
  return ::testing::AssertionSuccess();
}

TEST(ScriptConformance, Tree37CounterAndComparisonKinds) {
  // 37_precondition_halted_memory: "n := 0" once, then "n += 1; allow := n <= 2" per tick.
  auto root = Blackboard::Create();
  Compile("n := 0", *root).Execute();
  const Script bump = Compile("n += 1; allow := n <= 2", *root);
  const double expected_allow[] = {1.0, 1.0, 0.0, 0.0, 0.0, 0.0};
  for (int tick = 1; tick <= 6; ++tick) {
    bump.Execute();
    EXPECT_TRUE(HoldsInteger(*root, "n", tick)) << "tick " << tick;
    EXPECT_TRUE(HoldsDouble(*root, "allow", expected_allow[tick - 1])) << "tick " << tick;
  }
}

TEST(ScriptConformance, Tree39AutoremapIsolationAndRootScope) {
  // 39_subtree_autoremap: two auto-remapped SubTrees and one isolated one.
  auto root = Blackboard::Create();
  auto inc1 = Blackboard::Create(root, "inc1");
  inc1->EnableAutoRemap(true);
  auto inc2 = Blackboard::Create(root, "inc2");
  inc2->EnableAutoRemap(true);
  auto iso = Blackboard::Create(root, "iso");
  const Script init = Compile("count := 1", *root);
  const Script inca = Compile("count += 1; note := 'set'; _priv := count", *inc1);
  const Script incb = Compile("count += 1; _priv := count * 10", *inc2);
  const Script iso_calc = Compile("count := 100; @iso_total := 7", *iso);
  const Script check = Compile("count == 3 && note == 'set' && iso_total == 7", *root);

  init.Execute();
  inca.Execute();
  incb.Execute();
  iso_calc.Execute();
  EXPECT_TRUE(check.ExecuteAsCondition());

  EXPECT_TRUE(HoldsInteger(*root, "count", 3));
  EXPECT_EQ(root->Get<std::string>("note"), "set");
  EXPECT_FALSE(root->Get<std::int64_t>("_priv").has_value());  // "_priv": null
  EXPECT_TRUE(HoldsInteger(*root, "iso_total", 7));
  EXPECT_TRUE(HoldsInteger(*inc1, "_priv", 2));
  EXPECT_TRUE(HoldsDouble(*inc2, "_priv", 30.0));
  EXPECT_TRUE(HoldsInteger(*iso, "count", 100));
}

TEST(ScriptConformance, Tree38RemappedEntryKeepsTheParentsType) {
  // Conformance README item 12: `out_val := 0` in the parent stays an integer after
  // `result := in_val * factor` writes it through the remap {out_val}; factor="3" is an int.
  auto root = Blackboard::Create();
  Compile("x := 7; out_val := 0", *root).Execute();
  auto worker = Blackboard::Create(root, "worker");
  worker->AddRemap("result", "out_val");
  worker->AddRemap("in_val", "x");
  worker->Set("factor", 3);
  Compile("result := in_val * factor", *worker).Execute();
  EXPECT_TRUE(HoldsInteger(*root, "out_val", 21));
  EXPECT_FALSE(worker->LocalKeys().size() != 1) << "only factor is local";
}

TEST(ScriptConformance, Tree41ScriptConditionComparisons) {
  // 41_scriptcondition_comparisons: the three conditions for n = 1..7 with limit 4.
  auto root = Blackboard::Create();
  Compile("n := 0; limit := 4", *root).Execute();
  const Script bump = Compile("n += 1", *root);
  const Script le_limit = Compile("n <= limit || n == 6", *root);
  const Script not_two = Compile("n != 2 && !(n == 3)", *root);
  const Script gt_five = Compile("n > 5", *root);
  const bool expected_le[] = {true, true, true, true, false, true, false};
  const bool expected_not_two[] = {true, false, false, true, true, true, true};
  const bool expected_gt[] = {false, false, false, false, false, true, true};
  for (int tick = 1; tick <= 7; ++tick) {
    bump.Execute();
    EXPECT_EQ(le_limit.ExecuteAsCondition(), expected_le[tick - 1]) << "n = " << tick;
    EXPECT_EQ(not_two.ExecuteAsCondition(), expected_not_two[tick - 1]) << "n = " << tick;
    EXPECT_EQ(gt_five.ExecuteAsCondition(), expected_gt[tick - 1]) << "n = " << tick;
    EXPECT_TRUE(HoldsInteger(*root, "n", tick));
    EXPECT_TRUE(HoldsInteger(*root, "limit", 4));
  }
}

TEST(ScriptConformance, Tree43WhileCondition) {
  // 43_precond_while_control: _while="n != 3 && n < 5".
  auto root = Blackboard::Create();
  Compile("n := 0", *root).Execute();
  const Script bump = Compile("n += 1", *root);
  const Script guard = Compile("n != 3 && n < 5", *root);
  const bool expected[] = {true, true, false, true, false, false, false};
  for (int tick = 1; tick <= 7; ++tick) {
    bump.Execute();
    EXPECT_EQ(guard.ExecuteAsCondition(), expected[tick - 1]) << "n = " << tick;
  }
}

TEST(ScriptConformance, Tree45PostConditionCounters) {
  // 45_postconditions: the counters stay integers through every `+=`.
  auto root = Blackboard::Create();
  Compile("s := 0; f := 0; h := 0; p := 0", *root).Execute();
  const Script check = Compile("h == 1 && f >= 1 && p >= 1", *root);
  EXPECT_FALSE(check.ExecuteAsCondition());
  Compile("f += 1", *root).Execute();
  Compile("p += 1", *root).Execute();
  Compile("h += 1", *root).Execute();
  EXPECT_TRUE(check.ExecuteAsCondition());
  Compile("s += 1", *root).Execute();
  Compile("s += 10", *root).Execute();
  EXPECT_TRUE(HoldsInteger(*root, "s", 11));
  EXPECT_TRUE(HoldsInteger(*root, "f", 1));
  EXPECT_TRUE(HoldsInteger(*root, "h", 1));
  EXPECT_TRUE(HoldsInteger(*root, "p", 1));
  Compile("h += 100", *root).Execute();
  EXPECT_FALSE(check.ExecuteAsCondition());
}

TEST(ScriptConformance, Tree25And49CountersInSubtrees) {
  // 25_switch3_numeric "k := 0; k += 1"; 49_subtree_halted "halts += 1" inside an
  // auto-remapped SubTree writes the parent's entry.
  auto root = Blackboard::Create();
  Compile("k := 0; halts := 0", *root).Execute();
  auto runner = Blackboard::Create(root, "runner");
  runner->EnableAutoRemap(true);
  Compile("k += 1", *root).Execute();
  Compile("halts += 1", *runner).Execute();
  EXPECT_TRUE(HoldsInteger(*root, "k", 1));
  EXPECT_TRUE(HoldsInteger(*root, "halts", 1));
  EXPECT_TRUE(runner->LocalKeys().empty());
}

TEST(ScriptScopes, NamesResolveWhenCompilingNotWhenRunning) {
  auto root = Blackboard::Create();
  auto child = Blackboard::Create(root, "child");
  child->EnableAutoRemap(true);
  const Script script = Compile("shared := 1; _local := 2; @top := 3", *child);
  // The entries exist (empty) in the scopes that own them before the script ever runs.
  ASSERT_NE(root->Find("shared"), nullptr);
  EXPECT_FALSE(root->Find("shared")->has_value());
  EXPECT_EQ(child->LocalKeys(), std::vector<std::string>{"_local"});
  ASSERT_NE(root->Find("top"), nullptr);
  // A remap added after compiling does not redirect the compiled script.
  child->AddRemap("shared", "elsewhere");
  script.Execute();
  EXPECT_TRUE(HoldsInteger(*root, "shared", 1));
  EXPECT_TRUE(HoldsInteger(*child, "_local", 2));
  EXPECT_TRUE(HoldsInteger(*root, "top", 3));
  EXPECT_EQ(root->Find("elsewhere"), nullptr);
}

TEST(ScriptScopes, RootReferenceFromAnIsolatedSubtree) {
  auto root = Blackboard::Create();
  auto mid = Blackboard::Create(root, "mid");
  auto leaf = Blackboard::Create(mid, "mid/leaf");
  Compile("total := 5", *root).Execute();
  Compile("total := 1; @total += total", *leaf).Execute();
  EXPECT_TRUE(HoldsInteger(*root, "total", 6));
  EXPECT_TRUE(HoldsInteger(*leaf, "total", 1));
  EXPECT_EQ(mid->Find("total"), nullptr);
}

TEST(ScriptScopes, WritesReachTheWriteLog) {
  auto root = Blackboard::Create();
  WriteLog log;
  root->SetWriteLog(&log);
  Compile("a := 1; b := 2.5; a += 1; c := 'x'", *root).Execute();
  const std::vector<Entry*>& written = log.Drain();
  ASSERT_EQ(written.size(), 3u);
  EXPECT_EQ(written[0]->key(), "a");
  EXPECT_EQ(written[1]->key(), "b");
  EXPECT_EQ(written[2]->key(), "c");
  EXPECT_EQ(root->Find("a")->version(), 2u);
}

}  // namespace
}  // namespace talon::bt
