#include <gtest/gtest.h>

#include "bt/blackboard/blackboard.hpp"

namespace talon::bt {
namespace {

TEST(Value, StoresSmallTypesInlineAndCopiesThem) {
  Value text(std::string("a string long enough to leave the small buffer"));
  Value copy = text;
  ASSERT_NE(copy.TryGet<std::string>(), nullptr);
  EXPECT_EQ(*copy.TryGet<std::string>(), "a string long enough to leave the small buffer");
  EXPECT_EQ(copy.TryGet<int>(), nullptr);
}

TEST(Value, ParsesTextIntoTheRequestedType) {
  std::string error;
  Value parsed = Value::Parse(TypeOf<std::vector<double>>(), "1;2.5;3", error);
  ASSERT_FALSE(parsed.empty()) << error;
  EXPECT_EQ(*parsed.TryGet<std::vector<double>>(), (std::vector<double>{1.0, 2.5, 3.0}));
  Value bad = Value::Parse(TypeOf<int>(), "2.5", error);
  EXPECT_TRUE(bad.empty());
  EXPECT_NE(error.find("not an integer"), std::string::npos);
}

TEST(Value, NeverTurnsAFractionIntoAnInteger) {
  Value real(2.5);
  int out = 0;
  std::string error;
  EXPECT_FALSE(ConvertValue(real, out, error));
  Value integral(4.0);
  EXPECT_TRUE(ConvertValue(integral, out, error));
  EXPECT_EQ(out, 4);
}

TEST(Blackboard, AutoRemapSharesKeysButKeepsUnderscoreKeysLocal) {
  auto root = Blackboard::Create();
  auto child = Blackboard::Create(root, "sub");
  child->EnableAutoRemap(true);
  child->Set("shared", 1);
  child->Set("_private", 2);
  EXPECT_EQ(root->Get<int>("shared"), 1);
  EXPECT_FALSE(root->Get<int>("_private").has_value());
  EXPECT_EQ(child->Get<int>("_private"), 2);
}

TEST(Blackboard, ExplicitRemapAndRootReference) {
  auto root = Blackboard::Create();
  auto child = Blackboard::Create(root, "sub");
  child->AddRemap("v", "v00");
  child->Set("v", 7);
  child->Set("@top", 3);
  child->Set("local", 5);
  EXPECT_EQ(root->Get<int>("v00"), 7);
  EXPECT_EQ(root->Get<int>("top"), 3);
  EXPECT_FALSE(root->Get<int>("local").has_value());
}

TEST(WriteLog, RecordsEachWrittenEntryOnceInOrder) {
  auto root = Blackboard::Create();
  WriteLog log;
  root->SetWriteLog(&log);
  root->Set("b", 1);
  root->Set("a", 2);
  root->Set("b", 3);
  const auto& written = log.Drain();
  ASSERT_EQ(written.size(), 2u);
  EXPECT_EQ(written[0]->key(), "b");
  EXPECT_EQ(written[1]->key(), "a");
  EXPECT_TRUE(log.Drain().empty());
}

}  // namespace
}  // namespace talon::bt
