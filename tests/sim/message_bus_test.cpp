#include "sim/message_bus.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace talon::sim {
namespace {

TEST(MessageBusTest, DeliversAfterTheLatencyAndNotBefore) {
  MessageBus<std::string> bus(2, CommsSpec{.latency_s = 0.1}, 1);
  bus.Send(1, "hello", 2.0);
  EXPECT_TRUE(bus.Receive(1, 2.09).empty());
  const std::vector<std::string> arrived = bus.Receive(1, 2.1);
  ASSERT_EQ(arrived.size(), 1u);
  EXPECT_EQ(arrived[0], "hello");
  EXPECT_TRUE(bus.Receive(1, 5.0).empty());  // delivered once
}

TEST(MessageBusTest, BroadcastReachesEveryoneButTheSenderInOrder) {
  MessageBus<int> bus(3, CommsSpec{.latency_s = 0.0}, 1);
  bus.Broadcast(0, 1, 0.0);
  bus.Broadcast(0, 2, 0.0);
  EXPECT_TRUE(bus.Receive(0, 1.0).empty());
  EXPECT_EQ(bus.Receive(1, 0.0), (std::vector<int>{1, 2}));
  EXPECT_EQ(bus.Receive(2, 0.0), (std::vector<int>{1, 2}));
}

TEST(MessageBusTest, LossDropsTheExpectedShare) {
  // 20000 copies at 25 % loss: the share lost is within 4 standard deviations (0.0122) of 0.25.
  MessageBus<int> bus(2, CommsSpec{.latency_s = 0.0, .loss = 0.25}, 7);
  for (int k = 0; k < 20000; ++k)
    bus.Send(1, k, 0.0);
  const double lost = static_cast<double>(bus.lost()) / static_cast<double>(bus.sent());
  EXPECT_NEAR(lost, 0.25, 0.0122);
  EXPECT_EQ(bus.Receive(1, 0.0).size(), static_cast<std::size_t>(bus.sent() - bus.lost()));
}

TEST(MessageBusTest, JitterStaysWithinItsBoundAndTheSameSeedGivesTheSameRun) {
  const CommsSpec spec{.latency_s = 0.1, .jitter_s = 0.05};
  MessageBus<int> a(2, spec, 3);
  MessageBus<int> b(2, spec, 3);
  for (int k = 0; k < 100; ++k) {
    a.Send(1, k, 0.0);
    b.Send(1, k, 0.0);
  }
  EXPECT_TRUE(a.Receive(1, 0.0999).empty());
  const std::vector<int> early = a.Receive(1, 0.125);
  EXPECT_EQ(early, b.Receive(1, 0.125));
  EXPECT_GT(early.size(), 20u);  // about half arrive in the first half of the jitter
  EXPECT_LT(early.size(), 80u);
  EXPECT_EQ(a.Receive(1, 0.15).size() + early.size(), 100u);
}

TEST(MessageBusTest, RejectsBadSpecs) {
  EXPECT_THROW(MessageBus<int>(0, CommsSpec{}, 1), std::invalid_argument);
  EXPECT_THROW(MessageBus<int>(2, CommsSpec{.latency_s = -1.0}, 1), std::invalid_argument);
  EXPECT_THROW(MessageBus<int>(2, CommsSpec{.loss = 1.5}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace talon::sim
