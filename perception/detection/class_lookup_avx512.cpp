#include "perception/detection/class_lookup_avx512.hpp"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace talon::perception {

#if defined(__x86_64__)
__attribute__((target("avx512f,avx512bw,avx512vbmi"))) int LookUpClassesAvx512(
    const std::uint8_t* lut, const std::uint8_t* row_bgr, int stride, int count,
    std::uint8_t* dst) {
  if (stride != 1 && stride != 2) return 0;
  // Sixteen samples span the bytes [0, needed) from the first one.
  const int needed = 3 * (15 * stride + 1);
  const __mmask64 low = needed >= 64 ? ~__mmask64{0} : (__mmask64{1} << needed) - 1;
  const __mmask64 high = needed > 64 ? (__mmask64{1} << (needed - 64)) - 1 : 0;
  // Lane k of the indices gets sample k's r, g, b in its bytes 0, 1, 2 (and 0 in byte 3).
  alignas(64) std::uint8_t lift[64];
  for (int k = 0; k < 16; ++k) {
    lift[4 * k + 0] = static_cast<std::uint8_t>(3 * stride * k + 2);
    lift[4 * k + 1] = static_cast<std::uint8_t>(3 * stride * k + 1);
    lift[4 * k + 2] = static_cast<std::uint8_t>(3 * stride * k);
    lift[4 * k + 3] = 0;
  }
  const __m512i permute = _mm512_load_si512(lift);
  const __mmask64 channels = 0x7777777777777777ULL;
  const __m512i six_bits = _mm512_set1_epi32(0x3f3f3f);
  const __m512i r_field = _mm512_set1_epi32(0x3f);
  const __m512i g_field = _mm512_set1_epi32(0x3f << 6);
  const __m512i b_field = _mm512_set1_epi32(0x3f << 12);
  // The masked forms, all lanes on: the plain ones start from an undefined register, which
  // g++ 12 warns of (-Wmaybe-uninitialized).
  const __mmask16 all = 0xffff;
  int done = 0;
  for (; done + 16 <= count; done += 16) {
    const std::uint8_t* first = row_bgr + 3 * stride * done;
    const __m512i a = _mm512_maskz_loadu_epi8(low, first);
    const __m512i b = _mm512_maskz_loadu_epi8(high, first + 64);
    // t = r >> 2 | (g >> 2) << 8 | (b >> 2) << 16 per lane, then the fields packed to 6 bits.
    const __m512i rgb = _mm512_maskz_permutex2var_epi8(channels, a, permute, b);
    const __m512i t = _mm512_and_si512(_mm512_maskz_srli_epi32(all, rgb, 2), six_bits);
    const __m512i index = _mm512_or_si512(
        _mm512_and_si512(t, r_field),
        _mm512_or_si512(_mm512_and_si512(_mm512_maskz_srli_epi32(all, t, 2), g_field),
                        _mm512_and_si512(_mm512_maskz_srli_epi32(all, t, 4), b_field)));
    const __m512i classes = _mm512_mask_i32gather_epi32(_mm512_setzero_si512(), all, index, lut, 1);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + done),
                     _mm512_maskz_cvtepi32_epi8(all, classes));
  }
  return done;
}
#else
int LookUpClassesAvx512(const std::uint8_t*, const std::uint8_t*, int, int, std::uint8_t*) {
  return 0;
}
#endif

}  // namespace talon::perception
