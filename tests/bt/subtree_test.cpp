// SubTree: port remapping ({key}, {=}, literals, model defaults), _autoremap, @key, isolation,
// uids and paths across SubTree boundaries, and halting through a SubTree.
#include <gtest/gtest.h>

#include <cstdint>

#include "bt_test_support.hpp"

namespace talon::bt {
namespace {

using test::List;
using test::TreeTest;

class SubTreeTest : public TreeTest {};

constexpr const char* kWorkerTree = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="seq">
      <Script name="init" code="x := 3; result := 0"/>
      <SubTree ID="Worker" name="w" in_val="{x}" out_val="{result}" factor="2"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Worker">
    <Script name="calc" code="out_val := in_val * factor"/>
  </BehaviorTree>
</root>)";

TEST_F(SubTreeTest, RemappedPortsReadAndWriteTheParentEntries) {
  // Given a SubTree reading {x}, writing {result}, with the literal factor="2",
  Load(kWorkerTree);
  // when ticked, then the result lands in the parent, keeping the parent entry's integer type,
  // and the literal is an integer in the subtree's own blackboard (conformance items 11, 12):
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  ASSERT_NE(Board().Find("result"), nullptr);
  EXPECT_EQ(Board().Find("result")->value().kind(), ValueKind::kInteger);
  EXPECT_EQ(Board().Get<std::int64_t>("result"), 6);
  Blackboard* inner = tree_->FindBlackboard("w");
  ASSERT_NE(inner, nullptr);
  ASSERT_NE(inner->Find("factor"), nullptr);
  EXPECT_EQ(inner->Find("factor")->value().kind(), ValueKind::kInteger);
  EXPECT_EQ(Board().Find("factor"), nullptr);  // the literal stays in the subtree
}

TEST_F(SubTreeTest, UidsAreDepthFirstPreOrderWithTheSubTreeBeforeItsNodes) {
  Load(kWorkerTree);
  // uid | path   | type
  // 1   | seq    | Sequence
  // 2   | init   | Script
  // 3   | w      | SubTree
  // 4   | w/calc | Script
  ASSERT_EQ(tree_->nodes().size(), 4u);
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"seq", "Sequence"}, {"init", "Script"}, {"w", "SubTree"}, {"w/calc", "Script"}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const TreeNode& node = *tree_->nodes()[i];
    EXPECT_EQ(node.uid(), static_cast<int>(i + 1));
    EXPECT_EQ(node.path(), expected[i].first);
    EXPECT_EQ(node.registration_id(), expected[i].second);
    EXPECT_EQ(tree_->FindNode(static_cast<int>(i + 1)), &node);
  }
  EXPECT_EQ(tree_->FindNodeByPath("w/calc")->name(), "calc");
  ASSERT_EQ(tree_->subtrees().size(), 2u);
  EXPECT_EQ(tree_->subtrees()[1].instance_path, "w");
  EXPECT_EQ(tree_->subtrees()[1].tree_id, "Worker");
}

TEST_F(SubTreeTest, NestedSubTreesJoinInstanceNamesInPaths) {
  Load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="seq">
      <SubTree ID="Outer" name="outer"/>
      <AlwaysSuccess name="after"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Outer">
    <Sequence name="body">
      <SubTree ID="Inner" name="inner"/>
      <SubTree ID="Inner"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Inner">
    <AlwaysSuccess name="leaf"/>
  </BehaviorTree>
</root>)");
  // uid | path
  // 1   | seq
  // 2   | outer
  // 3   | outer/body
  // 4   | outer/inner
  // 5   | outer/inner/leaf
  // 6   | outer/Inner::6          (unnamed SubTree: its tree ID and uid)
  // 7   | outer/Inner::6/leaf
  // 8   | after
  const std::vector<std::string> paths = {"seq",
                                          "outer",
                                          "outer/body",
                                          "outer/inner",
                                          "outer/inner/leaf",
                                          "outer/Inner::6",
                                          "outer/Inner::6/leaf",
                                          "after"};
  ASSERT_EQ(tree_->nodes().size(), paths.size());
  for (std::size_t i = 0; i < paths.size(); ++i) {
    EXPECT_EQ(tree_->nodes()[i]->path(), paths[i]) << "uid " << i + 1;
  }
  EXPECT_NE(tree_->FindBlackboard("outer/inner"), nullptr);
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
}

TEST_F(SubTreeTest, EqualsSignRemapsAPortToTheSameKeyInTheParent) {
  Load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <SubTree ID="Bump" name="b" counter="{=}"/>
  </BehaviorTree>
  <BehaviorTree ID="Bump">
    <Script name="inc" code="counter += 1"/>
  </BehaviorTree>
</root>)");
  Board().Set("counter", 41);
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Board().Get<std::int64_t>("counter"), 42);
}

TEST_F(SubTreeTest, SubTreeWithoutRemappingIsIsolated) {
  // Given a parent entry y and a subtree that writes its own y without any remapping,
  Load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="seq">
      <Script name="init" code="y := 5"/>
      <SubTree ID="Own" name="own"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Own">
    <Script name="write" code="y := 1; z := 2"/>
  </BehaviorTree>
</root>)");
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  // then the parent's y is untouched and z does not leak out.
  EXPECT_EQ(Board().Get<std::int64_t>("y"), 5);
  EXPECT_FALSE(Board().Get<std::int64_t>("z").has_value());
  EXPECT_EQ(tree_->FindBlackboard("own")->Get<std::int64_t>("y"), 1);
}

TEST_F(SubTreeTest, AutoremapSharesEveryKeyExceptUnderscoreKeys) {
  // Given an _autoremap SubTree that reads x and writes shared and _local (tree 39),
  Load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="seq">
      <Script name="init" code="x := 10"/>
      <SubTree ID="Auto" name="auto" _autoremap="true"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Auto">
    <Script name="write" code="shared := x + 1; _local := 7"/>
  </BehaviorTree>
</root>)");
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  // then shared lands in the parent, _local stays in the subtree.
  EXPECT_EQ(Board().Get<double>("shared"), 11.0);
  EXPECT_FALSE(Board().Get<std::int64_t>("_local").has_value());
  EXPECT_EQ(tree_->FindBlackboard("auto")->Get<std::int64_t>("_local"), 7);
}

TEST_F(SubTreeTest, AtKeyReachesTheRootBlackboardFromAnyDepth) {
  Load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <SubTree ID="Outer" name="outer"/>
  </BehaviorTree>
  <BehaviorTree ID="Outer">
    <SubTree ID="Inner" name="inner"/>
  </BehaviorTree>
  <BehaviorTree ID="Inner">
    <Script name="write" code="@top := 7; local := @top + 1"/>
  </BehaviorTree>
</root>)");
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Board().Get<std::int64_t>("top"), 7);
  EXPECT_FALSE(Board().Get<double>("local").has_value());
  EXPECT_EQ(tree_->FindBlackboard("outer/inner")->Get<double>("local"), 8.0);
}

TEST_F(SubTreeTest, HaltCrossesTheSubTreeBoundary) {
  // Given a running SubTree under a ReactiveSequence whose gate fails on tick 2 (tree 49),
  Load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence name="rs">
      <TestCondition name="gate" script="SUCCESS,FAILURE,SUCCESS"/>
      <SubTree ID="Work" name="w"/>
    </ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="Work">
    <Sequence name="body">
      <TestAction name="a" script="RUNNING,SUCCESS"/>
    </Sequence>
  </BehaviorTree>
</root>)");
  // tick | root    | changes
  // 1    | RUNNING | rs I->R, gate I->S, w I->R, body I->R, a I->R, gate S->I
  // 2    | FAILURE | gate I->F, gate F->I, a R->I, body R->I, w R->I, rs R->F, rs F->I
  // 3    | RUNNING | rs I->R, gate I->S, w I->R, body I->R, a I->R, gate S->I   (a rewound)
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(),
            (List{"rs I->R", "gate I->S", "w I->R", "body I->R", "a I->R", "gate S->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"gate I->F", "gate F->I", "a R->I", "body R->I", "w R->I", "rs R->F",
                             "rs F->I"}));
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(),
            (List{"rs I->R", "gate I->S", "w I->R", "body I->R", "a I->R", "gate S->I"}));
}

TEST_F(SubTreeTest, ModelPortsGiveTypesAndDefaults) {
  // Given a TreeNodesModel declaring the subtree's ports with types and defaults,
  Load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <TreeNodesModel>
    <SubTree ID="Worker">
      <input_port name="in_val" type="int"/>
      <input_port name="factor" type="int" default="4"/>
      <output_port name="out_val" default="{product}"/>
    </SubTree>
  </TreeNodesModel>
  <BehaviorTree ID="Main">
    <Sequence name="seq">
      <Script name="init" code="x := 3"/>
      <SubTree ID="Worker" name="w" in_val="{x}"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Worker">
    <Script name="calc" code="out_val := in_val * factor"/>
  </BehaviorTree>
</root>)");
  // when ticked, then factor took its default and out_val its default remapping.
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Board().Get<double>("product"), 12.0);
  EXPECT_EQ(tree_->FindBlackboard("w")->Find("factor")->value().kind(), ValueKind::kInteger);
}

TEST_F(SubTreeTest, ModelPortsAreCheckedWhileLoading) {
  const std::string model = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <TreeNodesModel>
    <SubTree ID="Worker"><input_port name="factor" type="int"/></SubTree>
  </TreeNodesModel>
  <BehaviorTree ID="Main">
    )";
  const std::string tail = R"(
  </BehaviorTree>
  <BehaviorTree ID="Worker"><AlwaysSuccess/></BehaviorTree>
</root>)";
  // A value that is not an int,
  const LoadError bad =
      test::LoadErrorOf(factory_, model + R"(<SubTree ID="Worker" factor="abc"/>)" + tail);
  ASSERT_FALSE(bad.diagnostics().empty());
  EXPECT_NE(bad.diagnostics()[0].message.find("port 'factor' of subtree 'Worker' expects int"),
            std::string::npos)
      << bad.what();
  EXPECT_EQ(bad.diagnostics()[0].location.line, 6);
  EXPECT_EQ(bad.diagnostics()[0].location.column, 26);  // the f of factor
  // and a port the model does not declare, with a hint.
  const LoadError unknown =
      test::LoadErrorOf(factory_, model + R"(<SubTree ID="Worker" fator="2"/>)" + tail);
  ASSERT_FALSE(unknown.diagnostics().empty());
  EXPECT_NE(unknown.diagnostics()[0].message.find(
                "unknown port 'fator' of subtree 'Worker'; did you mean 'factor'?"),
            std::string::npos)
      << unknown.what();
}

TEST_F(SubTreeTest, SubTreeNodeDeclaresNoPortsOfItsOwn) {
  const NodeManifest* manifest = factory_.Find("SubTree");
  ASSERT_NE(manifest, nullptr);
  EXPECT_EQ(manifest->kind, NodeKind::kSubTree);
  EXPECT_TRUE(manifest->ports.empty());
}

TEST_F(SubTreeTest, NodeNamedLikeItsTypeGetsTheUidSuffixLikeBehaviorTreeCpp) {
  // Given nodes whose name equals their type ID, and one unnamed,
  LoadMain(R"(<Sequence name="Sequence">
      <AlwaysSuccess name="AlwaysSuccess"/>
      <AlwaysSuccess/>
    </Sequence>)");
  // then every one carries "::uid", as BT.CPP's createNodeFromXML appends it whenever the
  // instance name equals the type ID (conformance README, "Path"):
  // uid | path
  // 1   | Sequence::1
  // 2   | AlwaysSuccess::2
  // 3   | AlwaysSuccess::3
  EXPECT_EQ(tree_->nodes()[0]->path(), "Sequence::1");
  EXPECT_EQ(tree_->nodes()[1]->path(), "AlwaysSuccess::2");
  EXPECT_EQ(tree_->nodes()[2]->path(), "AlwaysSuccess::3");
}

TEST_F(SubTreeTest, LiteralPortsStayInTheSubTreeEvenWithAutoremap) {
  // Given an _autoremap SubTree with a literal port, the attributes in either order,
  for (const std::string attributes :
       {R"(_autoremap="true" k="3")", R"(k="3" _autoremap="true")"}) {
    SCOPED_TRACE(attributes);
    Load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="B" name="b" )" +
         attributes + R"(/></BehaviorTree>
  <BehaviorTree ID="B"><Script name="w" code="z := k + 1"/></BehaviorTree>
</root>)");
    EXPECT_EQ(Tick(), NodeStatus::kSuccess);
    // then the literal is set in the subtree's blackboard, never in the parent (BT.CPP disables
    // auto-remapping while it sets literals), and new keys are shared as usual.
    EXPECT_FALSE(Board().Get<std::int64_t>("k").has_value());
    EXPECT_EQ(tree_->FindBlackboard("b")->Get<std::int64_t>("k"), 3);
    EXPECT_EQ(Board().Get<double>("z"), 4.0);
  }
}

TEST_F(SubTreeTest, ExplicitRemapWinsOverAutoremap) {
  Load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="B" name="b" _autoremap="true" y="{other}"/></BehaviorTree>
  <BehaviorTree ID="B"><Script name="w" code="y := 5"/></BehaviorTree>
</root>)");
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Board().Get<std::int64_t>("other"), 5);
  EXPECT_FALSE(Board().Get<std::int64_t>("y").has_value());
}

TEST_F(SubTreeTest, RemappingsChainThroughNestedSubTrees) {
  Load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="A" name="a" x="{top}"/></BehaviorTree>
  <BehaviorTree ID="A"><SubTree ID="B" name="b" y="{x}"/></BehaviorTree>
  <BehaviorTree ID="B"><Script name="w" code="y := 5"/></BehaviorTree>
</root>)");
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Board().Get<std::int64_t>("top"), 5);
}

TEST_F(SubTreeTest, AutoremapReachesOnlyTheDirectParent) {
  // Given an _autoremap SubTree inside an isolated one,
  Load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="A" name="a"/></BehaviorTree>
  <BehaviorTree ID="A"><SubTree ID="B" name="b" _autoremap="true"/></BehaviorTree>
  <BehaviorTree ID="B"><Script name="w" code="y := 5"/></BehaviorTree>
</root>)");
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  // then y lands in a's blackboard and stops there.
  EXPECT_FALSE(Board().Get<std::int64_t>("y").has_value());
  EXPECT_EQ(tree_->FindBlackboard("a")->Get<std::int64_t>("y"), 5);
}

TEST_F(SubTreeTest, AtKeyWorksInPortsToo) {
  Load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="S" name="s"/></BehaviorTree>
  <BehaviorTree ID="S">
    <Sequence name="seq">
      <Repeat name="rep" num_cycles="{@n}"><AlwaysSuccess name="x"/></Repeat>
      <SetBlackboard name="set" value="7" output_key="@g"/>
    </Sequence>
  </BehaviorTree>
</root>)");
  Board().Set("n", 1);
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Board().Get<std::string>("g"), "7");
}

TEST_F(SubTreeTest, TypeClashIsFoundThroughARemap) {
  // Sleep's msec (unsigned) in the parent, Repeat's num_cycles (int) inside, both on {t}.
  const LoadError error =
      test::LoadErrorOf(factory_, R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><Sequence><Sleep msec="{t}"/><SubTree ID="S" d="{t}"/></Sequence></BehaviorTree>
  <BehaviorTree ID="S"><Repeat num_cycles="{d}"><AlwaysSuccess/></Repeat></BehaviorTree>
</root>)");
  ASSERT_FALSE(error.diagnostics().empty());
  EXPECT_NE(error.diagnostics()[0].message.find("blackboard key 'd' is an int here"),
            std::string::npos)
      << error.what();
  EXPECT_EQ(error.diagnostics()[0].location.line, 3);
}

TEST_F(SubTreeTest, SkippedSubTreeRootMakesTheSubTreeSkipped) {
  Load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="B" name="b"/></BehaviorTree>
  <BehaviorTree ID="B"><AlwaysFailure name="f" _skipIf="true"/></BehaviorTree>
</root>)");
  EXPECT_EQ(Tick(), NodeStatus::kSkipped);
}

TEST_F(SubTreeTest, TwoInstancesOfOneTreeHaveTheirOwnNodesAndBlackboards) {
  Load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Parallel name="par">
      <SubTree ID="W" name="w1" out="{r1}" n="1"/>
      <SubTree ID="W" name="w2" out="{r2}" n="2"/>
    </Parallel>
  </BehaviorTree>
  <BehaviorTree ID="W">
    <Sequence name="s">
      <TestAction name="a" script="RUNNING,SUCCESS"/>
      <Script name="c" code="out := n * 10"/>
    </Sequence>
  </BehaviorTree>
</root>)");
  // uid: par 1, w1 2, w1/s 3, w1/a 4, w1/c 5, w2 6, w2/s 7, w2/a 8, w2/c 9
  EXPECT_EQ(Node("w1/a").uid(), 4);
  EXPECT_EQ(Node("w2/a").uid(), 8);
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Board().Get<double>("r1"), 10.0);
  EXPECT_EQ(Board().Get<double>("r2"), 20.0);
}

TEST_F(SubTreeTest, RemapToAnAtKeyReachesTheRoot) {
  Load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="A" name="a"/></BehaviorTree>
  <BehaviorTree ID="A"><SubTree ID="B" name="b" x="{@g}"/></BehaviorTree>
  <BehaviorTree ID="B"><Script name="w" code="x := 4"/></BehaviorTree>
</root>)");
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  EXPECT_EQ(Board().Get<std::int64_t>("g"), 4);
}

}  // namespace
}  // namespace talon::bt
