// WritePalette writes a Groot2 <TreeNodesModel>; LoadPalette reads it back, so trees for
// node types this program does not implement can still be checked.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bt/core/ports.hpp"
#include "bt/core/sync_action_node.hpp"
#include "bt/xml/palette_writer.hpp"
#include "bt_test_support.hpp"

namespace talon::bt {
namespace {

class PopBalloon : public SyncActionNode {
 public:
  static constexpr std::string_view kDescription = "Flies through the balloon <id> & \"pops\" it.";
  static PortList Ports() {
    return {InputPort<int>("id", "balloon to pop").AtLeast(1),
            InputPort<double>("speed", "1.5", "approach speed, m/s").Positive(),
            OutputPort<bool>("popped", "{popped}", "whether it popped"),
            InOutPort<std::string>("log", "appended to")};
  }
  PopBalloon(std::string name, const NodeConfig& config)
      : SyncActionNode(std::move(name), config) {}

 private:
  NodeStatus OnTick() override { return NodeStatus::kSuccess; }
};

class BalloonInView : public ConditionNode {
 public:
  BalloonInView(std::string name, const NodeConfig& config)
      : ConditionNode(std::move(name), config) {}

 private:
  bool Check() override { return true; }
};

class PaletteTest : public ::testing::Test {
 protected:
  void SetUp() override {
    factory_.Register<PopBalloon>("PopBalloon");
    factory_.Register<BalloonInView>("BalloonInView");
    // CTest runs each case in its own process, in parallel: one file per case.
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    path_ = std::filesystem::path(::testing::TempDir()) / ("talon_palette_" + name + ".xml");
    std::ofstream(path_) << WritePalette(factory_, /*include_builtins=*/false);
  }

  NodeFactory factory_;
  std::filesystem::path path_;
};

TEST_F(PaletteTest, WrittenPaletteLoadsBackWithKindsPortsAndDescriptions) {
  // Given a palette written from a factory with two mission types,
  // when loaded into a factory that does not implement them,
  NodeFactory other;
  LoadPalette(path_.string(), other);
  // then both types come back with their kind, ports and descriptions.
  const NodeManifest* pop = other.Find("PopBalloon");
  ASSERT_NE(pop, nullptr);
  EXPECT_EQ(pop->kind, NodeKind::kAction);
  EXPECT_EQ(pop->builder, nullptr);
  EXPECT_EQ(pop->description, "Flies through the balloon <id> & \"pops\" it.");
  ASSERT_EQ(pop->ports.size(), 4u);
  const PortInfo* original_ports = factory_.Find("PopBalloon")->ports.data();
  for (std::size_t i = 0; i < pop->ports.size(); ++i) {
    SCOPED_TRACE(pop->ports[i].name);
    EXPECT_EQ(pop->ports[i].name, original_ports[i].name);
    EXPECT_EQ(pop->ports[i].direction, original_ports[i].direction);
    EXPECT_EQ(pop->ports[i].type_name, original_ports[i].type_name);
    EXPECT_EQ(pop->ports[i].type, original_ports[i].type);
    EXPECT_EQ(pop->ports[i].default_text, original_ports[i].default_text);
    EXPECT_EQ(pop->ports[i].description, original_ports[i].description);
    EXPECT_EQ(pop->ports[i].constraint.ToString(), original_ports[i].constraint.ToString());
  }
  EXPECT_EQ(pop->FindPort("speed")->constraint.ToString(), "> 0");
  const NodeManifest* in_view = other.Find("BalloonInView");
  ASSERT_NE(in_view, nullptr);
  EXPECT_EQ(in_view->kind, NodeKind::kCondition);
}

TEST_F(PaletteTest, BuiltinsAreLeftOutUnlessAskedFor) {
  const std::string without = WritePalette(factory_, false);
  EXPECT_EQ(without.find("ID=\"Sequence\""), std::string::npos);
  EXPECT_NE(without.find("ID=\"PopBalloon\""), std::string::npos);
  const std::string with = WritePalette(factory_, true);
  EXPECT_NE(with.find("<Control ID=\"Sequence\""), std::string::npos);
  EXPECT_NE(with.find("<Decorator ID=\"Timeout\""), std::string::npos);
  // Loading a palette with built-ins does not replace the engine's own types.
  const std::filesystem::path full =
      std::filesystem::path(::testing::TempDir()) / "talon_palette_full.xml";
  std::ofstream(full) << with;
  NodeFactory other;
  LoadPalette(full.string(), other);
  ASSERT_NE(other.Find("Sequence"), nullptr);
  EXPECT_NE(other.Find("Sequence")->builder, nullptr);
  EXPECT_NE(other.Find("Timeout")->FindPort("msec"), nullptr);
}

TEST_F(PaletteTest, TreesUsingPaletteTypesAreCheckedAndRunAsStubs) {
  NodeFactory other;
  LoadPalette(path_.string(), other);
  const std::string xml = test::MainTree(R"(<Sequence name="seq">
      <BalloonInView name="see"/>
      <PopBalloon name="pop" id="3"/>
    </Sequence>)");
  // A typo in a palette port is reported with a hint,
  const LoadError typo =
      test::LoadErrorOf(other, test::MainTree(R"(<PopBalloon name="pop" speeed="2"/>)"));
  ASSERT_FALSE(typo.diagnostics().empty());
  EXPECT_NE(typo.diagnostics()[0].message.find("did you mean 'speed'?"), std::string::npos)
      << typo.what();
  // so is a literal its constraint (read back from the palette's metadata) rejects,
  const LoadError slow =
      test::LoadErrorOf(other, test::MainTree(R"(<PopBalloon name="pop" speed="-1"/>)"));
  ASSERT_FALSE(slow.diagnostics().empty());
  EXPECT_EQ(slow.diagnostics()[0].message, "port 'speed' of PopBalloon 'pop' must be > 0, got -1");
  // a palette type cannot run without an implementation,
  const LoadError unimplemented = test::LoadErrorOf(other, xml);
  ASSERT_FALSE(unimplemented.diagnostics().empty());
  EXPECT_NE(unimplemented.diagnostics()[0].message.find("has no implementation"), std::string::npos)
      << unimplemented.what();
  // and with stubs it runs: the action stub is RUNNING,SUCCESS, the condition stub SUCCESS.
  LoadOptions options;
  options.stub_unimplemented = true;
  Tree tree = TreeLoader(other).LoadText(xml, options, "test.xml");
  EXPECT_EQ(tree.TickOnce(0.0), NodeStatus::kRunning);
  EXPECT_EQ(tree.TickOnce(0.0), NodeStatus::kSuccess);
}

TEST_F(PaletteTest, PaletteIsWellFormedTreeNodesModelXml) {
  const std::string xml = WritePalette(factory_, false);
  EXPECT_EQ(xml.rfind("<?xml", 0), 0u);
  EXPECT_NE(xml.find("<root BTCPP_format=\"4\">"), std::string::npos);
  EXPECT_NE(xml.find("<input_port name=\"speed\" type=\"double\" default=\"1.5\">"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<output_port name=\"popped\" type=\"bool\" default=\"{popped}\">"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<inout_port name=\"log\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("&lt;id&gt; &amp; &quot;pops&quot;"), std::string::npos) << xml;
  // Constraints go where BehaviorTree.CPP 4.10's own model export puts a node's metadata
  // (one attribute per <Metadata>, after the ports), which its loader does not act on.
  EXPECT_NE(xml.find("      <MetadataFields>\n"
                     "        <Metadata constraint_id=\"&gt;= 1\"/>\n"
                     "        <Metadata constraint_speed=\"&gt; 0\"/>\n"
                     "      </MetadataFields>\n"
                     "    </Action>"),
            std::string::npos)
      << xml;
  // A type without constraints has no MetadataFields.
  EXPECT_EQ(xml.find("<MetadataFields>"), xml.rfind("<MetadataFields>")) << xml;
}

TEST_F(PaletteTest, AMalformedConstraintInAPaletteIsALoadErrorAtItsAttribute) {
  const std::filesystem::path bad =
      std::filesystem::path(::testing::TempDir()) / "talon_palette_bad_constraint.xml";
  std::ofstream(bad) << R"(<root BTCPP_format="4"><TreeNodesModel>
<Action ID="Hover"><input_port name="height_m" type="double" default="2"/>
<MetadataFields><Metadata constraint_height_m="&gt;= 3"/><Metadata constraint_speed="&gt; 0"/>
<Metadata constraint_height_m="about 2"/></MetadataFields></Action>
</TreeNodesModel></root>)";
  NodeFactory other;
  try {
    LoadPalette(bad.string(), other);
    ADD_FAILURE() << "loaded";
  } catch (const LoadError& error) {
    ASSERT_EQ(error.diagnostics().size(), 3u) << error.what();
    EXPECT_EQ(error.diagnostics()[0].message,
              "port 'height_m' of 'Hover': default must be >= 3, got 2");
    EXPECT_EQ(error.diagnostics()[0].location.line, 3);
    EXPECT_EQ(error.diagnostics()[1].message, "constraint for unknown port 'speed' of 'Hover'");
    EXPECT_NE(error.diagnostics()[2].message.find("constraint of port 'height_m' of 'Hover': "),
              std::string::npos)
        << error.diagnostics()[2].message;
  }
}

}  // namespace
}  // namespace talon::bt
