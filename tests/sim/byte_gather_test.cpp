#include "sim/byte_gather.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

namespace talon::sim {
namespace {

// out[j] = in[source[j]], the loop the gather must agree with.
std::vector<std::uint8_t> PlainGather(const std::vector<std::uint8_t>& in,
                                      const std::vector<std::int32_t>& source) {
  std::vector<std::uint8_t> out;
  for (const std::int32_t s : source)
    out.push_back(in[s]);
  return out;
}

TEST(ByteGather, AgreesWithThePlainLoopOnAnyMap) {
  if (!ByteGather::Supported()) GTEST_SKIP() << "no AVX-512 VBMI on this machine";
  // given random input bytes and maps of every kind: runs that rise (as a lens row's), jumps
  // back and forth, bytes from anywhere (a window each), the input's last byte, and a tail
  // shorter than a block
  std::mt19937 random(5);
  std::vector<std::uint8_t> in(5000);
  for (std::uint8_t& byte : in)
    byte = static_cast<std::uint8_t>(random());
  std::vector<std::int32_t> source;
  for (int run = 0; run < 200; ++run) {
    const int start = static_cast<int>(random() % 4900);
    for (int k = 0; k < static_cast<int>(random() % 40); ++k)
      source.push_back(start + k);
  }
  for (int k = 0; k < 300; ++k)
    source.push_back(static_cast<std::int32_t>(random() % in.size()));
  source.push_back(4999);
  source.push_back(0);
  for (int k = 0; k < 37; ++k)
    source.push_back(4999 - k);
  ASSERT_NE(source.size() % 64, 0u);
  // when it is gathered, over a dirty output
  const ByteGather gather(source, static_cast<std::int32_t>(in.size()));
  std::vector<std::uint8_t> out(source.size(), 7);
  gather.Apply(in.data(), out.data());
  // then every byte is the plain loop's
  EXPECT_EQ(out, PlainGather(in, source));
}

TEST(ByteGather, ConsecutiveBytesTakeOnePermuteABlock) {
  if (!ByteGather::Supported()) GTEST_SKIP() << "no AVX-512 VBMI on this machine";
  // given a map that copies 640 consecutive bytes from an offset
  std::vector<std::int32_t> source;
  for (int j = 0; j < 640; ++j)
    source.push_back(100 + j);
  // when the gather is built, then each 64-byte block reads its window alone
  EXPECT_EQ(ByteGather(source, 1000).permute_count(), 10);
}

}  // namespace
}  // namespace talon::sim
