#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "perception/cpu/cpu_features.hpp"

namespace talon::sim {

/// A fixed gather of bytes, out[j] = in[source[j]], done 64 output bytes at a time with
/// AVX-512 VBMI's two-table byte permute (vpermi2b): each block of 64 output bytes reads its
/// bytes from a few 64-byte windows of the input, found when the gather is built, two windows
/// a permute. A lens's map takes a block's 21 pixels from one or two rows of its ideal image, so
/// most blocks are one permute and a store, where copying its runs of consecutive pixels costs a
/// loop and a branch a run (runs are six pixels long on average). Bytes are copied, never
/// computed: the result is the same as the plain loop's, on any machine that can run it.
class ByteGather {
 public:
  /// Whether this machine has the instructions (AVX-512 F, BW and VBMI).
  static bool Supported() { return perception::HasAvx512Vbmi(); }

  /// source[j] in [0, source_bytes): the input byte output byte j takes. source_bytes >= 64.
  ByteGather(std::span<const std::int32_t> source, std::int32_t source_bytes);

  /// out[j] = in[source[j]] for every j; in holds source_bytes bytes, out source.size(). Needs
  /// Supported().
  void Apply(const std::uint8_t* in, std::uint8_t* out) const;

  /// How many permutes a pass takes (for tests and benchmarks: about 1.2 a block for a lens).
  int permute_count() const { return static_cast<int>(masks_.size()); }

 private:
  /// Per permute: where its two windows in[a, a + 64) and in[b, b + 64) start (a, b in turn),
  /// where its 64 indices into them (< 64: window a) start in index_, and which of the block's
  /// bytes it provides (the block's first permute provides all of them, later ones overwrite
  /// theirs).
  std::vector<std::int32_t> windows_;
  std::vector<std::int32_t> index_at_;
  std::vector<std::uint64_t> masks_;
  /// The distinct index vectors, 64 bytes each.
  std::vector<std::uint8_t> index_;
  /// Permutes per 64-byte block of the output.
  std::vector<std::uint8_t> permutes_;
  /// The sources of the output's last bytes, after its whole blocks.
  std::vector<std::int32_t> tail_;
};

}  // namespace talon::sim
