#include "sim/byte_gather.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>

#include "sim/check.hpp"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace talon::sim {
namespace {

constexpr int kBlock = 64;

#if defined(__x86_64__)
__attribute__((target("avx512f,avx512bw,avx512vbmi"))) void GatherBlocks(
    const std::int32_t* window, const std::uint64_t* mask, const std::uint8_t* indices,
    const std::int32_t* index_at, const std::uint8_t* permutes, std::size_t blocks,
    const std::uint8_t* in, std::uint8_t* out) {
  for (std::size_t block = 0; block < blocks; ++block) {
    __m512i bytes = _mm512_permutex2var_epi8(_mm512_loadu_si512(in + window[0]),
                                             _mm512_loadu_si512(indices + *index_at),
                                             _mm512_loadu_si512(in + window[1]));
    window += 2;
    ++mask;
    ++index_at;
    for (int k = 1; k < permutes[block]; ++k, window += 2, ++mask, ++index_at) {
      const __m512i more = _mm512_permutex2var_epi8(_mm512_loadu_si512(in + window[0]),
                                                    _mm512_loadu_si512(indices + *index_at),
                                                    _mm512_loadu_si512(in + window[1]));
      bytes = _mm512_mask_blend_epi8(*mask, bytes, more);
    }
    _mm512_storeu_si512(out + kBlock * block, bytes);
  }
}
#endif

}  // namespace

ByteGather::ByteGather(std::span<const std::int32_t> source, std::int32_t source_bytes) {
  TALON_SIM_CHECK(source_bytes >= kBlock);
  // Blocks that skip a byte at the same places share their indices: kept once (a lens's 17k
  // permutes need 7k), the table read each frame shrinks from about the image's size to less
  // than half of it.
  std::map<std::array<std::uint8_t, kBlock>, std::int32_t> stored;
  const std::size_t blocks = source.size() / kBlock;
  for (std::size_t block = 0; block < blocks; ++block) {
    const std::span<const std::int32_t> bytes = source.subspan(block * kBlock, kBlock);
    // Windows in the order the block first needs them: a lens row's sources rise, so a window
    // that starts at the first byte no earlier window holds covers as much as one can.
    std::vector<std::int32_t> windows;
    std::uint8_t index[kBlock] = {};
    int window_of[kBlock] = {};
    for (int j = 0; j < kBlock; ++j) {
      const std::int32_t s = bytes[j];
      TALON_SIM_CHECK(s >= 0 && s < source_bytes);
      auto held = std::find_if(windows.begin(), windows.end(),
                               [&](std::int32_t w) { return s >= w && s < w + kBlock; });
      if (held == windows.end()) {
        windows.push_back(std::min(s, source_bytes - kBlock));
        held = windows.end() - 1;
      }
      const int w = static_cast<int>(held - windows.begin());
      window_of[j] = w;
      index[j] = static_cast<std::uint8_t>((w % 2) * kBlock + (s - *held));
    }
    const int permutes = static_cast<int>(windows.size() + 1) / 2;
    TALON_SIM_CHECK(permutes <= 255);
    permutes_.push_back(static_cast<std::uint8_t>(permutes));
    for (int k = 0; k < permutes; ++k) {
      const std::int32_t a = windows[2 * k];
      const std::int32_t b = 2 * k + 1 < static_cast<int>(windows.size()) ? windows[2 * k + 1] : a;
      std::uint64_t mask = 0;
      std::array<std::uint8_t, kBlock> indices{};
      for (int j = 0; j < kBlock; ++j) {
        const bool mine = window_of[j] / 2 == k;
        if (mine) mask |= std::uint64_t{1} << j;
        indices[j] = mine ? index[j] : 0;
      }
      const auto [at, added] =
          stored.try_emplace(indices, static_cast<std::int32_t>(index_.size()));
      if (added) index_.insert(index_.end(), indices.begin(), indices.end());
      index_at_.push_back(at->second);
      windows_.push_back(a);
      windows_.push_back(b);
      masks_.push_back(mask);
    }
  }
  tail_.assign(source.begin() + static_cast<std::ptrdiff_t>(blocks * kBlock), source.end());
  for (std::int32_t s : tail_)
    TALON_SIM_CHECK(s >= 0 && s < source_bytes);
}

void ByteGather::Apply(const std::uint8_t* in, std::uint8_t* out) const {
  TALON_SIM_CHECK(Supported());
#if defined(__x86_64__)
  GatherBlocks(windows_.data(), masks_.data(), index_.data(), index_at_.data(), permutes_.data(),
               permutes_.size(), in, out);
#endif
  std::uint8_t* tail = out + kBlock * permutes_.size();
  for (std::size_t j = 0; j < tail_.size(); ++j)
    tail[j] = in[tail_[j]];
}

}  // namespace talon::sim
