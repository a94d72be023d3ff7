// TreeLoader: compact and explicit syntax, choosing the main tree, TreeNodesModel types,
// stubs for unimplemented or chosen leaf types, and includes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bt_test_support.hpp"

namespace talon::bt {
namespace {

using test::List;
using test::TreeTest;

class TreeLoaderTest : public TreeTest {};

TEST_F(TreeLoaderTest, ExplicitSyntaxBuildsTheSameNodesAsCompactSyntax) {
  // Given one tree in the explicit syntax Groot2 writes,
  Load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Control ID="Sequence" name="seq">
      <Condition ID="TestCondition" name="c" script="SUCCESS"/>
      <Decorator ID="Inverter" name="inv">
        <Action ID="AlwaysFailure" name="f"/>
      </Decorator>
      <SubTree ID="Leaf" name="sub"/>
    </Control>
  </BehaviorTree>
  <BehaviorTree ID="Leaf"><Action ID="TestAction" name="a" script="RUNNING,SUCCESS"/></BehaviorTree>
</root>)");
  // then the nodes have their types and kinds, and tick as the compact ones would:
  // uid | path  | type
  // 1   | seq   | Sequence
  // 2   | c     | TestCondition
  // 3   | inv   | Inverter
  // 4   | f     | AlwaysFailure
  // 5   | sub   | SubTree
  // 6   | sub/a | TestAction
  const List types = {"Sequence",      "TestCondition", "Inverter",
                      "AlwaysFailure", "SubTree",       "TestAction"};
  ASSERT_EQ(tree_->nodes().size(), types.size());
  for (std::size_t i = 0; i < types.size(); ++i) {
    EXPECT_EQ(tree_->nodes()[i]->registration_id(), types[i]);
  }
  EXPECT_EQ(tree_->nodes()[1]->kind(), NodeKind::kCondition);
  EXPECT_EQ(tree_->nodes()[2]->kind(), NodeKind::kDecorator);
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
}

TEST_F(TreeLoaderTest, TheMainTreeIsTheAttributeTheOptionOrTheOnlyTree) {
  const std::string two_trees = R"(<root BTCPP_format="4" main_tree_to_execute="B">
  <BehaviorTree ID="A"><AlwaysSuccess name="in_a"/></BehaviorTree>
  <BehaviorTree ID="B"><AlwaysFailure name="in_b"/></BehaviorTree>
</root>)";
  Load(two_trees);
  EXPECT_EQ(tree_->main_tree_id(), "B");
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  LoadOptions options;
  options.main_tree_id = "A";
  Load(two_trees, options);
  EXPECT_EQ(tree_->main_tree_id(), "A");
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  Load(R"(<root BTCPP_format="4"><BehaviorTree ID="Only"><AlwaysSuccess/></BehaviorTree></root>)");
  EXPECT_EQ(tree_->main_tree_id(), "Only");
}

TEST_F(TreeLoaderTest, StubsReplaceChosenLeafTypesEvenWhenImplemented) {
  LoadOptions options;
  options.stubs["AlwaysSuccess"] = "RUNNING,FAILURE";
  LoadMain(R"(<Sequence name="seq"><AlwaysSuccess name="s"/></Sequence>)", options);
  // tick | root    | changes
  // 1    | RUNNING | seq I->R, s I->R
  // 2    | FAILURE | s R->F, s F->I, seq R->F, seq F->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"seq I->R", "s I->R"}));
  EXPECT_EQ(Tick(), NodeStatus::kFailure);
  EXPECT_EQ(Changes(), (List{"s R->F", "s F->I", "seq R->F", "seq F->I"}));
  EXPECT_EQ(Node("s").registration_id(), "AlwaysSuccess");
}

TEST_F(TreeLoaderTest, StubsRewindWhenHalted) {
  LoadOptions options;
  options.stubs["AlwaysSuccess"] = "RUNNING,FAILURE";
  LoadMain(R"(<AlwaysSuccess name="s"/>)", options);
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  tree_->Halt();
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
}

TEST_F(TreeLoaderTest, TypesDeclaredInTheFileRunAsStubsWhenAsked) {
  // Given mission types declared only in the file's TreeNodesModel,
  const std::string xml = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <TreeNodesModel>
    <Action ID="FlyTo"><input_port name="target" type="std::string"/></Action>
    <Condition ID="BatteryOk"/>
    <Control ID="Mission"/>
    <Decorator ID="Guard"/>
  </TreeNodesModel>
  <BehaviorTree ID="Main">
    <Mission name="m">
      <BatteryOk name="bat"/>
      <Guard name="g"><FlyTo name="fly" target="pole_3"/></Guard>
    </Mission>
  </BehaviorTree>
</root>)";
  // when loaded with stubs for unimplemented types,
  LoadOptions options;
  options.stub_unimplemented = true;
  options.default_action_stub = "RUNNING,SUCCESS";
  Load(xml, options);
  // then the control behaves as a Sequence, the decorator passes the result through, the
  // action returns its stub list and the condition succeeds:
  // tick | root    | changes
  // 1    | RUNNING | m I->R, bat I->S, g I->R, fly I->R
  // 2    | SUCCESS | fly R->S, g R->S, fly S->I, bat S->I, g S->I, m R->S, m S->I
  EXPECT_EQ(Tick(), NodeStatus::kRunning);
  EXPECT_EQ(Changes(), (List{"m I->R", "bat I->S", "g I->R", "fly I->R"}));
  EXPECT_EQ(Tick(), NodeStatus::kSuccess);
  const List changes = Changes();
  EXPECT_EQ(changes.front(), "fly R->S");
  EXPECT_EQ(changes.back(), "m S->I");
  EXPECT_EQ(Node("fly").registration_id(), "FlyTo");
  EXPECT_EQ(Node("bat").kind(), NodeKind::kCondition);
}

TEST_F(TreeLoaderTest, ModelTypesStillCheckTheirPorts) {
  const std::string xml = R"(<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="FlyTo"><input_port name="target" type="std::string"/></Action>
  </TreeNodesModel>
  <BehaviorTree ID="Main">
    <FlyTo name="fly" targt="pole_3"/>
  </BehaviorTree>
</root>)";
  LoadOptions options;
  options.stub_unimplemented = true;
  const LoadError error = test::LoadErrorOf(factory_, xml, options);
  ASSERT_FALSE(error.diagnostics().empty());
  EXPECT_NE(error.diagnostics()[0].message.find("unknown port 'targt' on FlyTo; did you mean "
                                                "'target'?"),
            std::string::npos)
      << error.what();
  EXPECT_EQ(error.diagnostics()[0].location.line, 6);
  EXPECT_EQ(error.diagnostics()[0].location.column, 23);
}

TEST_F(TreeLoaderTest, IncludedTreesAreUsableAsSubTrees) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "talon_tree_loader_include";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "library.xml")
      << R"(<root BTCPP_format="4"><BehaviorTree ID="Lib"><AlwaysFailure name="f"/></BehaviorTree></root>)";
  std::ofstream(dir / "main.xml") << R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <include path="library.xml"/>
  <BehaviorTree ID="Main"><Inverter name="inv"><SubTree ID="Lib" name="lib"/></Inverter></BehaviorTree>
</root>)";
  Tree tree = TreeLoader(factory_).LoadFile((dir / "main.xml").string());
  EXPECT_EQ(tree.TickOnce(0.0), NodeStatus::kSuccess);
  EXPECT_EQ(tree.FindNodeByPath("lib/f")->registration_id(), "AlwaysFailure");
  EXPECT_EQ(std::filesystem::path(tree.source_file()).filename(), "main.xml");
}

TEST_F(TreeLoaderTest, MovingATreeOntoALoadedTreeReplacesIt) {
  // Given two loaded trees, whose nodes, configs and port texts live in their arenas,
  Tree tree = TreeLoader(factory_).LoadText(
      R"(<root BTCPP_format="4"><BehaviorTree ID="A"><Sequence name="a">
  <Script name="s" code="x := 1"/><AlwaysSuccess name="ok"/></Sequence></BehaviorTree></root>)",
      {}, "a.xml");
  Tree other = TreeLoader(factory_).LoadText(
      R"(<root BTCPP_format="4"><BehaviorTree ID="B"><Inverter name="b">
  <Script name="s" code="y := 2"/></Inverter></BehaviorTree></root>)",
      {}, "b.xml");
  // when one is moved onto the other (the old nodes go before the arena they live in),
  tree = std::move(other);
  // then the tree is the moved one and ticks as it would have:
  // tick | b (Inverter) | s (Script)
  // 1    | FAILURE      | SUCCESS, y := 2
  EXPECT_EQ(tree.main_tree_id(), "B");
  EXPECT_EQ(tree.TickOnce(0.0), NodeStatus::kFailure);
  EXPECT_EQ(tree.root_blackboard().Get<std::int64_t>("y"), 2);
  EXPECT_EQ(tree.FindNodeByPath("a"), nullptr);
}

TEST_F(TreeLoaderTest, AnIncludeCycleIsALoadError) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "talon_tree_loader_cycle";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "a.xml") << "<root BTCPP_format=\"4\">\n  <include path=\"b.xml\"/>\n"
                                  "<BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree></root>";
  std::ofstream(dir / "b.xml") << "<root BTCPP_format=\"4\">\n  <include path=\"a.xml\"/>\n"
                                  "<BehaviorTree ID=\"B\"><AlwaysSuccess/></BehaviorTree></root>";
  try {
    TreeLoader(factory_).LoadFile((dir / "a.xml").string());
    ADD_FAILURE() << "loaded";
  } catch (const LoadError& error) {
    EXPECT_NE(std::string(error.what()).find("include cycle"), std::string::npos) << error.what();
    EXPECT_EQ(error.diagnostics()[0].location.line, 2);
  }
}

TEST_F(TreeLoaderTest, AMissingFileIsALoadErrorNamingIt) {
  try {
    TreeLoader(factory_).LoadFile("/nonexistent/mission.xml");
    ADD_FAILURE() << "loaded";
  } catch (const LoadError& error) {
    EXPECT_EQ(error.diagnostics()[0].location.file, "/nonexistent/mission.xml");
    EXPECT_NE(error.diagnostics()[0].message.find("cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace talon::bt
