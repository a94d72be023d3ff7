// Every load error names the file, line and column, what is wrong and what was expected, with
// the nearest valid name as a hint. Each case checks the message and the location.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "bt/core/ports.hpp"
#include "bt/core/sync_action_node.hpp"
#include "bt_test_support.hpp"

namespace talon::bt {
namespace {

/// A mission leaf with a typo-prone name and an output port.
class FlyToBalloon : public SyncActionNode {
 public:
  static PortList Ports() {
    return {InputPort<double>("speed", "1.0", "m/s"), OutputPort<int>("balloon", "id reached")};
  }
  FlyToBalloon(std::string name, const NodeConfig& config)
      : SyncActionNode(std::move(name), config) {}

 private:
  NodeStatus OnTick() override { return NodeStatus::kSuccess; }
};

class LoadErrorsTest : public ::testing::Test {
 protected:
  void SetUp() override { factory_.Register<FlyToBalloon>("FlyToBalloon"); }

  // Loads `xml` as "mission.xml" and checks its first diagnostic.
  void ExpectError(const std::string& xml, const std::string& message_part, int line, int column,
                   const LoadOptions& options = {}) {
    try {
      TreeLoader(factory_).LoadText(xml, options, "mission.xml");
      ADD_FAILURE() << "loaded:\n" << xml;
    } catch (const LoadError& error) {
      ASSERT_FALSE(error.diagnostics().empty());
      const Diagnostic& first = error.diagnostics()[0];
      EXPECT_NE(first.message.find(message_part), std::string::npos)
          << "message: " << first.message << "\nexpected to contain: " << message_part;
      EXPECT_EQ(first.location.file, "mission.xml");
      EXPECT_EQ(first.location.line, line) << first.ToString();
      EXPECT_EQ(first.location.column, column) << first.ToString();
      // what() is the compiler-style "file:line:col: error: message" line.
      EXPECT_NE(std::string(error.what())
                    .find("mission.xml:" + std::to_string(line) + ":" + std::to_string(column) +
                          ": error: "),
                std::string::npos)
          << error.what();
    }
  }

  NodeFactory factory_;
};

// Trees in this file are laid out so the line of the problem is easy to count:
// line 1 is <root>, line 2 <BehaviorTree>, line 3 the root node.
std::string Tree3(const std::string& line3) {
  return "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"M\">\n" + line3 +
         "\n</BehaviorTree>\n</root>";
}

TEST_F(LoadErrorsTest, MalformedXml) {
  ExpectError(Tree3("<Sequence>\n  <AlwaysSuccess/>\n</Sequenc>"),
              "malformed XML: end tag </Sequenc> does not match <Sequence> opened at line 3", 5, 1);
  ExpectError(Tree3("  <AlwaysSuccess name=ok/>"),
              "malformed XML: expected a quoted value for attribute 'name'", 3, 23);
  ExpectError("<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"M\">\n", "is never closed", 2, 1);
  ExpectError(Tree3("  <Script code=\"a && b\"/>"), "'&' must start an entity", 3, 19);
}

TEST_F(LoadErrorsTest, WrongRootTag) {
  ExpectError("<?xml version=\"1.0\"?>\n<tree BTCPP_format=\"4\"/>",
              "the root element is <tree>, expected <root BTCPP_format=\"4\">", 2, 1);
}

TEST_F(LoadErrorsTest, MissingOrWrongFormatVersion) {
  ExpectError("<root>\n<BehaviorTree ID=\"M\"><AlwaysSuccess/></BehaviorTree>\n</root>",
              "<root> has no BTCPP_format attribute; expected BTCPP_format=\"4\"", 1, 1);
  ExpectError(
      "<root  BTCPP_format=\"3\">\n<BehaviorTree ID=\"M\"><AlwaysSuccess/></BehaviorTree>"
      "\n</root>",
      "BTCPP_format=\"3\" is not supported", 1, 8);
}

TEST_F(LoadErrorsTest, UnknownNodeTypeWithHint) {
  ExpectError(Tree3("<Sequence>\n      <FlyToBaloon/>\n</Sequence>"),
              "unknown node type 'FlyToBaloon'; did you mean 'FlyToBalloon'?", 4, 7);
  ExpectError(Tree3("  <Sequense><AlwaysSuccess/></Sequense>"),
              "unknown node type 'Sequense'; did you mean 'Sequence'?", 3, 3);
  ExpectError(Tree3("<Action ID=\"AlwaysSucces\"/>"),
              "unknown node type 'AlwaysSucces'; did you mean 'AlwaysSuccess'?", 3, 1);
  // No hint for a name that is nothing like a known one.
  try {
    TreeLoader(factory_).LoadText(Tree3("<Zzyzx/>"), {}, "mission.xml");
    ADD_FAILURE();
  } catch (const LoadError& error) {
    EXPECT_EQ(error.diagnostics()[0].message.find("did you mean"), std::string::npos)
        << error.what();
  }
}

TEST_F(LoadErrorsTest, WrongNumberOfChildren) {
  ExpectError(Tree3("<Sequence name=\"empty\"/>"), "Sequence needs at least 1 child, has 0", 3, 1);
  ExpectError(Tree3("<Inverter>\n<AlwaysSuccess/>\n<AlwaysFailure/>\n</Inverter>"),
              "Inverter takes exactly 1 child, has 2", 3, 1);
  ExpectError(Tree3("<Sequence>\n  <ForceSuccess/>\n</Sequence>"),
              "ForceSuccess takes exactly 1 child, has 0", 4, 3);
  ExpectError(Tree3("<AlwaysSuccess><AlwaysFailure/></AlwaysSuccess>"),
              "AlwaysSuccess takes no children (it is Action), has 1", 3, 1);
  ExpectError(Tree3("<IfThenElse><AlwaysSuccess/></IfThenElse>"),
              "IfThenElse takes 2 to 3 children, has 1", 3, 1);
  ExpectError(
      "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"M\">\n<AlwaysSuccess/>"
      "<AlwaysSuccess/></BehaviorTree>\n</root>",
      "BehaviorTree 'M' must have exactly 1 child (its root node), has 2", 2, 3);
  ExpectError("<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"M\"/>\n</root>",
              "BehaviorTree 'M' must have exactly 1 child (its root node), has 0", 2, 1);
}

TEST_F(LoadErrorsTest, UnknownPortWithHint) {
  ExpectError(Tree3("<Sleep name=\"nap\" msecs=\"10\"/>"),
              "unknown port 'msecs' on Sleep; did you mean 'msec'? (its ports: msec)", 3, 19);
  ExpectError(Tree3("<FlyToBalloon sped=\"2\"/>"),
              "unknown port 'sped' on FlyToBalloon; did you mean 'speed'?", 3, 15);
  ExpectError(Tree3("<AlwaysSuccess _skipif=\"true\"/>"),
              "unknown attribute '_skipif' on AlwaysSuccess; did you mean '_skipIf'?", 3, 16);
}

TEST_F(LoadErrorsTest, ValueThatDoesNotConvertToThePortType) {
  ExpectError(Tree3("<Sleep name=\"nap\" msec=\"ten\"/>"), "port 'msec' of Sleep expects unsigned",
              3, 19);
  ExpectError(Tree3("<FlyToBalloon speed=\"fast\"/>"),
              "port 'speed' of FlyToBalloon expects double", 3, 15);
}

TEST_F(LoadErrorsTest, MissingRequiredPort) {
  ExpectError(Tree3("<Sequence>\n  <Sleep name=\"nap\"/>\n</Sequence>"),
              "missing required port 'msec' on Sleep 'nap' (unsigned)", 4, 3);
}

TEST_F(LoadErrorsTest, MissingMainTree) {
  ExpectError(
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Mian\">\n<BehaviorTree "
      "ID=\"Main\"><AlwaysSuccess/></BehaviorTree>\n</root>",
      "main_tree_to_execute names 'Mian', but there is no BehaviorTree with that ID; did "
      "you mean 'Main'?",
      1, 24);
  ExpectError("<root BTCPP_format=\"4\">\n</root>", "the file defines no <BehaviorTree>", 1, 1);
  LoadOptions options;
  options.main_tree_id = "Other";
  try {
    TreeLoader(factory_).LoadText(Tree3("<AlwaysSuccess/>"), options, "mission.xml");
    ADD_FAILURE();
  } catch (const LoadError& error) {
    EXPECT_NE(error.diagnostics()[0].message.find("no BehaviorTree with ID 'Other'"),
              std::string::npos)
        << error.what();
    EXPECT_EQ(error.diagnostics()[0].location.file, "mission.xml");
  }
}

TEST_F(LoadErrorsTest, SeveralTreesAndNoMainTree) {
  ExpectError(
      "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>\n"
      "<BehaviorTree ID=\"B\"><AlwaysSuccess/></BehaviorTree>\n</root>",
      "several trees (A, B) and no main tree; add main_tree_to_execute=\"...\" to <root>", 1, 1);
}

TEST_F(LoadErrorsTest, UnknownSubTree) {
  ExpectError(
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n<BehaviorTree ID=\"Main\">\n"
      "  <SubTree ID=\"Wroker\"/>\n</BehaviorTree>\n"
      "<BehaviorTree ID=\"Worker\"><AlwaysSuccess/></BehaviorTree>\n</root>",
      "unknown subtree 'Wroker'; did you mean 'Worker'?", 3, 12);
}

TEST_F(LoadErrorsTest, SubTreeCycle) {
  ExpectError(
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
      "<BehaviorTree ID=\"Main\"><SubTree ID=\"A\"/></BehaviorTree>\n"
      "<BehaviorTree ID=\"A\"><SubTree ID=\"B\"/></BehaviorTree>\n"
      "<BehaviorTree ID=\"B\">\n  <SubTree ID=\"A\"/>\n</BehaviorTree>\n</root>",
      "subtree cycle: Main -> A -> B -> A", 5, 12);
  ExpectError(
      "<root BTCPP_format=\"4\">\n"
      "<BehaviorTree ID=\"Main\"><Sequence><SubTree ID=\"Main\"/></Sequence></BehaviorTree>"
      "\n</root>",
      "subtree cycle: Main -> Main", 2, 44);
}

TEST_F(LoadErrorsTest, TypeClashOnASharedKey) {
  // Repeat's num_cycles is an int, Sleep's msec an unsigned.
  ExpectError(Tree3("<Repeat num_cycles=\"{k}\">\n  <Sleep msec=\"{k}\"/>\n</Repeat>"),
              "blackboard key 'k' is an unsigned here (Sleep.msec), but mission.xml:3:9 reads it "
              "as int (Repeat.num_cycles)",
              4, 10);
}

TEST_F(LoadErrorsTest, ScriptSyntaxErrorPointsAtTheCharacterInTheFile) {
  // '*' is column 10 of the script, and the script starts at column 15 of line 3.
  ExpectError(Tree3("<Script code=\"x := 1 + * 2\"/>"),
              "expected an expression after '+', found '*'", 3, 24);
  // Entities count as the one character they stand for: '*' is column 11 of the decoded
  // script "n <= 2 && * 3", column 22 of the attribute's raw text, which starts at column 15.
  ExpectError(Tree3("<Script code=\"n &lt;= 2 &amp;&amp; * 3\"/>"),
              "expected an expression after '&&', found '*'", 3, 36);
  // In a pre-condition attribute, on the second line of a multi-line script.
  ExpectError(Tree3("<AlwaysSuccess _skipIf=\"a == 1 ||\n    b == \"/>"),
              "script syntax error in _skipIf", 4, 10);
  // In a Precondition's `if` port.
  ExpectError(Tree3("<Precondition if=\"(a\"><AlwaysSuccess/></Precondition>"),
              "expected ')' to close the '('", 3, 21);
}

TEST_F(LoadErrorsTest, TreeIdEqualToANodeType) {
  ExpectError(
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Sequence\">\n"
      "<BehaviorTree ID=\"Sequence\"><AlwaysSuccess/></BehaviorTree>\n</root>",
      "tree ID 'Sequence' is also the name of a node type (Control)", 2, 15);
  ExpectError(
      "<root BTCPP_format=\"4\">\n"
      "<BehaviorTree  ID=\"FlyToBalloon\"><AlwaysSuccess/></BehaviorTree>\n</root>",
      "tree ID 'FlyToBalloon' is also the name of a node type (Action)", 2, 16);
}

TEST_F(LoadErrorsTest, OutputPortGivenALiteral) {
  ExpectError(Tree3("<FlyToBalloon balloon=\"3\"/>"),
              "output port 'balloon' of FlyToBalloon must name a blackboard key, like "
              "\"{balloon}\"; got \"3\"",
              3, 15);
}

TEST_F(LoadErrorsTest, IncludeOfAMissingFile) {
  ExpectError(
      "<root BTCPP_format=\"4\">\n  <include path=\"missing_subtrees.xml\"/>\n"
      "<BehaviorTree ID=\"M\"><AlwaysSuccess/></BehaviorTree>\n</root>",
      "cannot read included file 'missing_subtrees.xml'", 2, 12);
}

TEST_F(LoadErrorsTest, IncludedFilesResolveRelativeToTheIncludingFile) {
  // Given a mission file including a file of subtrees next to it,
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "talon_load_errors_include";
  std::filesystem::create_directories(dir / "lib");
  std::ofstream(dir / "lib" / "subtrees.xml")
      << "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Leaf\">\n  <Sleep/>\n</BehaviorTree>\n"
         "</root>\n";
  std::ofstream(dir / "mission.xml")
      << "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
         "<include path=\"lib/subtrees.xml\"/>\n"
         "<BehaviorTree ID=\"Main\"><SubTree ID=\"Leaf\"/></BehaviorTree>\n</root>\n";
  // when loaded, then a problem inside the included file is reported at its own file and line.
  try {
    TreeLoader(factory_).LoadFile((dir / "mission.xml").string());
    ADD_FAILURE();
  } catch (const LoadError& error) {
    const Diagnostic& first = error.diagnostics()[0];
    EXPECT_NE(first.message.find("missing required port 'msec'"), std::string::npos)
        << error.what();
    EXPECT_EQ(std::filesystem::path(first.location.file).filename(), "subtrees.xml");
    EXPECT_EQ(first.location.line, 3);
    EXPECT_EQ(first.location.column, 3);
  }
}

TEST_F(LoadErrorsTest, CheckFileReportsEveryProblemOfEveryTree) {
  // Given a file with two bad trees (only one of them the main tree),
  const std::filesystem::path path =
      std::filesystem::path(::testing::TempDir()) / "talon_check_file.xml";
  std::ofstream(path) << "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
                         "<BehaviorTree ID=\"Main\">\n  <Sequence>\n    <Sleep/>\n"
                         "    <Inverter/>\n  </Sequence>\n</BehaviorTree>\n"
                         "<BehaviorTree ID=\"Spare\">\n  <FlyToBaloon/>\n</BehaviorTree>\n"
                         "</root>\n";
  // when checked, then all three problems are listed with their lines.
  const std::vector<Diagnostic> problems = TreeLoader(factory_).CheckFile(path.string(), {});
  std::vector<int> lines;
  for (const Diagnostic& problem : problems)
    lines.push_back(problem.location.line);
  EXPECT_EQ(lines, (std::vector<int>{4, 5, 9}));
  // and a file of several trees that names none of them is a problem too, at <root>, as it
  // is for a run,
  std::ofstream(path) << "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"A\"><AlwaysSuccess/>"
                         "</BehaviorTree>\n<BehaviorTree ID=\"B\"><AlwaysSuccess/>"
                         "</BehaviorTree>\n</root>\n";
  const std::vector<Diagnostic> unnamed = TreeLoader(factory_).CheckFile(path.string(), {});
  ASSERT_EQ(unnamed.size(), 1u);
  EXPECT_NE(unnamed[0].message.find("several trees (A, B) and no main tree"), std::string::npos)
      << unnamed[0].ToString();
  EXPECT_EQ(unnamed[0].location.line, 1);
  EXPECT_EQ(unnamed[0].location.column, 1);
  // unless the caller names the tree to run;
  LoadOptions main_b;
  main_b.main_tree_id = "B";
  EXPECT_TRUE(TreeLoader(factory_).CheckFile(path.string(), main_b).empty());
  // and a valid file gives none.
  std::ofstream(path) << "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><AlwaysSuccess/>"
                         "</BehaviorTree></root>";
  EXPECT_TRUE(TreeLoader(factory_).CheckFile(path.string(), {}).empty());
}

TEST_F(LoadErrorsTest, EveryProblemOfTheTreeIsReportedAtOnce) {
  // Given three problems on lines 4, 5 and 6,
  try {
    TreeLoader(factory_).LoadText(
        "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"M\">\n<Sequence>\n<Sleep/>\n<Nope/>\n"
        "<Sleep msec=\"x\"/>\n</Sequence>\n</BehaviorTree>\n</root>\n",
        {}, "mission.xml");
    ADD_FAILURE() << "loaded";
  } catch (const LoadError& error) {
    // then all three are in the one LoadError, in file order.
    ASSERT_EQ(error.diagnostics().size(), 3u) << error.what();
    EXPECT_EQ(error.diagnostics()[0].location.line, 4);
    EXPECT_EQ(error.diagnostics()[1].location.line, 5);
    EXPECT_EQ(error.diagnostics()[2].location.line, 6);
  }
}

TEST_F(LoadErrorsTest, WindowsLineEndingsDoNotShiftLocations) {
  ExpectError(
      "<root BTCPP_format=\"4\">\r\n<BehaviorTree ID=\"M\">\r\n  <Sleep/>\r\n"
      "</BehaviorTree>\r\n</root>\r\n",
      "missing required port 'msec'", 3, 3);
}

TEST_F(LoadErrorsTest, CommentsAndTextAreNotChildren) {
  NodeFactory factory;
  Tree tree = TreeLoader(factory).LoadText(
      "<?xml version=\"1.0\"?>\n<!-- mission -->\n<root BTCPP_format=\"4\"><!-- a -->"
      "<BehaviorTree ID=\"M\"><!-- b --><Inverter><!-- c -->text<![CDATA[ <x> ]]>"
      "<AlwaysFailure/></Inverter></BehaviorTree></root>",
      {}, "mission.xml");
  EXPECT_EQ(tree.TickOnce(0.0), NodeStatus::kSuccess);
}

std::string NestedInverters(int depth) {
  std::string xml = "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\">";
  for (int i = 0; i < depth; ++i)
    xml += "<Inverter>";
  xml += "<AlwaysSuccess/>";
  for (int i = 0; i < depth; ++i)
    xml += "</Inverter>";
  return xml + "</BehaviorTree></root>";
}

TEST(LoadErrorsDeathTest, NestingTooDeepIsALoadErrorNotACrash) {
  // Given a tree nested 200 deep, then it loads and ticks (200 inverters: SUCCESS),
  NodeFactory factory;
  Tree tree = TreeLoader(factory).LoadText(NestedInverters(200), {}, "mission.xml");
  EXPECT_EQ(tree.TickOnce(0.0), NodeStatus::kSuccess);
  // and given one nested 100000 deep, then loading it is a LoadError, not a stack overflow
  // (run in a child process, so a crash fails this test rather than the suite).
  EXPECT_EXIT(
      {
        NodeFactory child_factory;
        try {
          TreeLoader(child_factory).LoadText(NestedInverters(100000), {}, "mission.xml");
          std::fprintf(stderr, "loaded\n");
          std::exit(1);
        } catch (const LoadError& error) {
          std::fprintf(stderr, "%s\n", error.what());
          std::exit(0);
        }
      },
      ::testing::ExitedWithCode(0), "mission.xml:1:");
}

TEST(LoadErrorsDeathTest, SubTreeChainTooDeepIsALoadErrorNotACrash) {
  // Given 20000 trees, each only a SubTree of the next (no cycle, but as deep as nesting),
  std::string xml = "<root BTCPP_format=\"4\" main_tree_to_execute=\"T0\">\n";
  for (int i = 0; i < 20000; ++i) {
    xml += "<BehaviorTree ID=\"T" + std::to_string(i) + "\"><SubTree ID=\"T" +
           std::to_string(i + 1) + "\"/></BehaviorTree>\n";
  }
  xml += "<BehaviorTree ID=\"T20000\"><AlwaysSuccess/></BehaviorTree>\n</root>";
  // then loading it is a LoadError, not a stack overflow.
  EXPECT_EXIT(
      {
        NodeFactory factory;
        try {
          TreeLoader(factory).LoadText(xml, {}, "mission.xml");
          std::exit(1);
        } catch (const LoadError& error) {
          std::fprintf(stderr, "%s\n", error.what());
          std::exit(0);
        }
      },
      ::testing::ExitedWithCode(0), "mission.xml:");
}

}  // namespace
}  // namespace talon::bt
