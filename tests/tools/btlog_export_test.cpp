// The FileLogger2 layout of `talon trace export --btlog`, read back byte by byte.
#include "tools/viewer/btlog_export.hpp"

#include <gtest/gtest.h>

#include <cstdint>

#include "tools/viewer/trace_file.hpp"

namespace {

using talon::viewer::ReadTraceFile;
using talon::viewer::ToBtlog;

std::uint64_t LittleEndian(const std::string& bytes, std::size_t at, int count) {
  std::uint64_t value = 0;
  for (int i = count - 1; i >= 0; --i) {
    value = (value << 8) | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(i)]);
  }
  return value;
}

TEST(BtlogExport, HasTheFileLogger2HeaderXmlAndNineBytesPerTransition) {
  const auto trace = ReadTraceFile(std::string(TALON_VIEWER_FIXTURES) + "/two_uav_mission.jsonl");
  const std::string log = ToBtlog(*trace.FindRun(0));
  const std::string magic = "BTCPP4-FileLogger2";
  ASSERT_EQ(log.substr(0, magic.size()), magic);
  EXPECT_EQ(log[magic.size()], 1);  // protocol
  const std::size_t xml_size = LittleEndian(log, magic.size() + 1, 4);
  const std::string xml = log.substr(magic.size() + 5, xml_size);
  EXPECT_NE(xml.find("<BehaviorTree ID=\"Hunt\" _fullpath=\"\">"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<ApproachWhileInFrame name=\"approach\" _uid=\"4\""), std::string::npos);
  EXPECT_NE(xml.find("<Action ID=\"ApproachWhileInFrame\">"), std::string::npos) << xml;
  const std::size_t first_transition = magic.size() + 5 + xml_size + 8;
  // UAV 0's fixture has 5 + 2 + 5 + 2 + 8 changes.
  ASSERT_EQ(log.size() - first_transition, 22u * 9u);
  // The third tick's second change: approach (uid 4) to FAILURE (3) at t = 1 s.
  const std::size_t failure = first_transition + (5 + 2 + 1) * 9;
  EXPECT_EQ(LittleEndian(log, failure, 6), 1000000u);
  EXPECT_EQ(LittleEndian(log, failure + 6, 2), 4u);
  EXPECT_EQ(LittleEndian(log, failure + 8, 1), 3u);
}

TEST(BtlogExport, PutsEachSubtreeInstanceInItsOwnBehaviorTree) {
  const auto trace =
      ReadTraceFile(std::string(TALON_VIEWER_FIXTURES) + "/dry_run_mbzirc_single.jsonl");
  const std::string xml = talon::viewer::BtlogTreeXml(*trace.FindRun(0));
  EXPECT_NE(xml.find("<SubTree ID=\"Intercept\" _fullpath=\"intercept\" _uid=\"15\"/>"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<BehaviorTree ID=\"Intercept\" _fullpath=\"intercept\">\n"
                     "    <Sequence name=\"attempt\" _uid=\"16\">"),
            std::string::npos)
      << xml;
}

}  // namespace
