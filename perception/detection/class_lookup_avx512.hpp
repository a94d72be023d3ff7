#pragma once

#include <cstdint>

namespace talon::perception {

/// ColourSegmenter::ClassBits of every stride-th pixel of one BGR row, sixteen at a time:
/// dst[k] = lut[(b >> 2) << 12 | (g >> 2) << 6 | r >> 2] of pixel k * stride, for k < count,
/// stride 1 or 2. Byte permutes lift the sixteen pixels' channels into the lanes of the
/// indices, and one gather reads their classes, where the scalar loop spends three loads and
/// the arithmetic per pixel. lut holds 2^18 entries and three bytes more (the gather reads four
/// bytes at each index). Returns how many it did (a multiple of 16; the rest is the caller's),
/// never reading past the row's last sampled pixel.
int LookUpClassesAvx512(const std::uint8_t* lut, const std::uint8_t* row_bgr, int stride, int count,
                        std::uint8_t* dst);

}  // namespace talon::perception
