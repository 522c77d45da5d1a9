// 16-bit output rows, four or eight pixels per vector instruction.
//
// A pixel 0xXXRRGGBB read as two 16-bit lanes is (0xGGBB, 0xXXRR): masked
// with 0x00ff they give blue and red, shifted right by 8 green (and the X
// byte, which the multiply-add below weighs by 0). Blue and red are both
// quantised to 31 levels with the pixel's threshold in both lanes, so one
// multiply-add-divide does both, a second one does green; a multiply-add of lane pairs then forms r << 11 | g << 5 |
// b in each 32-bit lane. The Bayer pattern repeats every four pixels, so one
// threshold vector serves a whole row.
//
// floor(x / 255) = ((x + 1) * 257) >> 16 exactly for every x < 65535 (checked
// for all of them in the tests): the +1 is part of the threshold, leaving
// one multiply-low, one add and one multiply-high per vector.
//
// x86-64 always has SSE2; AVX2 (eight pixels per instruction) is used when
// the processor reports it. Elsewhere (the Pi's NEON) the compiler's vector
// extensions express the same arithmetic.
#include "render/convert_565.h"

#include <cstring>

// RH_PORTABLE_565 selects the portable loop on x86 too (to test it there).
#if defined(__x86_64__) && !defined(RH_PORTABLE_565)
#include <immintrin.h>
#endif

namespace render::detail {

namespace {

inline std::uint16_t level(std::uint32_t channel, std::uint16_t max, std::uint16_t threshold_plus_one)
{
    const auto v = static_cast<std::uint16_t>(channel & 0xff);
    const auto x = static_cast<std::uint16_t>(v * max + threshold_plus_one);
    return static_cast<std::uint16_t>((std::uint32_t{x} * 257u) >> 16);
}

std::uint16_t pixel_565(std::uint32_t c, std::uint16_t t, bool red_high)
{
    const std::uint16_t r = level(c >> 16, 31, t), g = level(c >> 8, 63, t), b = level(c, 31, t);
    return static_cast<std::uint16_t>(red_high ? (r << 11 | g << 5 | b) : (b << 11 | g << 5 | r));
}

void tail(std::uint32_t* s, int from, int width, std::uint8_t* d, const std::uint16_t threshold[4], bool red_high,
          const std::uint32_t* clear)
{
    for (int x = from; x < width; ++x) {
        const std::uint32_t c = s[x];
        if (clear)
            s[x] = *clear;
        const std::uint16_t out = pixel_565(c, threshold[x & 3], red_high);
        std::memcpy(d + 2 * x, &out, 2);
    }
}

#if defined(__x86_64__) && !defined(RH_PORTABLE_565)

// The multiply-add weights of the (low, high) lanes: (1, 2048) puts red
// (high lane) on top, (2048, 1) blue. SSE2 packs 32-bit lanes with signed
// saturation only, so the top channel is first lowered by 16 (the packed
// value is then the pixel minus 32768) and the sign bit flipped back.
struct lane_weights {
    std::int16_t low, high;
};
constexpr lane_weights weights(bool red_high) { return red_high ? lane_weights{1, 2048} : lane_weights{2048, 1}; }

inline __m128i quad_sse2(__m128i c, __m128i t, __m128i weight, __m128i bias)
{
    const __m128i rb = _mm_and_si128(c, _mm_set1_epi32(0x00ff00ff));
    const __m128i g = _mm_srli_epi16(c, 8);
    const __m128i qrb = _mm_mulhi_epu16(_mm_add_epi16(_mm_mullo_epi16(rb, _mm_set1_epi16(31)), t), _mm_set1_epi16(257));
    const __m128i qg = _mm_mulhi_epu16(_mm_add_epi16(_mm_mullo_epi16(g, _mm_set1_epi16(63)), t), _mm_set1_epi16(257));
    return _mm_add_epi32(_mm_madd_epi16(_mm_sub_epi16(qrb, bias), weight), _mm_madd_epi16(qg, _mm_set1_epi32(32)));
}

template <bool clear>
int row_sse2(std::uint32_t* s, int width, std::uint8_t* d, const std::uint16_t* th, bool red_high, std::uint32_t rgb)
{
    const auto t = [&](int k) { return static_cast<short>(th[k]); };
    const __m128i thresholds = _mm_setr_epi16(t(0), t(0), t(1), t(1), t(2), t(2), t(3), t(3));
    const lane_weights w = weights(red_high);
    const __m128i weight = _mm_set1_epi32(static_cast<int>(static_cast<std::uint16_t>(w.low) | std::uint32_t(w.high) << 16));
    const __m128i bias = red_high ? _mm_set1_epi32(16 << 16) : _mm_set1_epi32(16);
    const __m128i fill = _mm_set1_epi32(static_cast<int>(rgb));
    const __m128i flip = _mm_set1_epi16(static_cast<short>(0x8000));
    int x = 0;
    for (; x + 8 <= width; x += 8) {
        auto* in = reinterpret_cast<__m128i*>(s + x);
        const __m128i a = _mm_loadu_si128(in), b = _mm_loadu_si128(in + 1);
        if constexpr (clear) {
            _mm_storeu_si128(in, fill);
            _mm_storeu_si128(in + 1, fill);
        }
        const __m128i packed = _mm_packs_epi32(quad_sse2(a, thresholds, weight, bias), quad_sse2(b, thresholds, weight, bias));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(d + 2 * x), _mm_xor_si128(packed, flip));
    }
    return x;
}

// AVX2 packs with unsigned saturation, so no bias; its packs work within
// each 128-bit half, so the quarters are put back in order after.
__attribute__((target("avx2"))) inline __m256i quad_avx2(__m256i c, __m256i t, __m256i weight)
{
    const __m256i rb = _mm256_and_si256(c, _mm256_set1_epi32(0x00ff00ff));
    const __m256i g = _mm256_srli_epi16(c, 8);
    const __m256i k257 = _mm256_set1_epi16(257);
    const __m256i qrb = _mm256_mulhi_epu16(_mm256_add_epi16(_mm256_mullo_epi16(rb, _mm256_set1_epi16(31)), t), k257);
    const __m256i qg = _mm256_mulhi_epu16(_mm256_add_epi16(_mm256_mullo_epi16(g, _mm256_set1_epi16(63)), t), k257);
    return _mm256_add_epi32(_mm256_madd_epi16(qrb, weight), _mm256_madd_epi16(qg, _mm256_set1_epi32(32)));
}

template <bool clear>
__attribute__((target("avx2"))) int row_avx2(std::uint32_t* s, int width, std::uint8_t* d, const std::uint16_t* th, bool red_high,
                                             std::uint32_t rgb)
{
    const auto t = [&](int k) { return static_cast<short>(th[k]); };
    const __m256i thresholds = _mm256_setr_epi16(t(0), t(0), t(1), t(1), t(2), t(2), t(3), t(3), t(0), t(0), t(1), t(1), t(2), t(2),
                                                 t(3), t(3));
    const lane_weights w = weights(red_high);
    const __m256i weight = _mm256_set1_epi32(static_cast<int>(static_cast<std::uint16_t>(w.low) | std::uint32_t(w.high) << 16));
    const __m256i fill = _mm256_set1_epi32(static_cast<int>(rgb));
    int x = 0;
    for (; x + 16 <= width; x += 16) {
        auto* in = reinterpret_cast<__m256i*>(s + x);
        const __m256i a = _mm256_loadu_si256(in), b = _mm256_loadu_si256(in + 1);
        if constexpr (clear) {
            _mm256_storeu_si256(in, fill);
            _mm256_storeu_si256(in + 1, fill);
        }
        const __m256i packed = _mm256_packus_epi32(quad_avx2(a, thresholds, weight), quad_avx2(b, thresholds, weight));
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(d + 2 * x), _mm256_permute4x64_epi64(packed, 0xd8));
    }
    return x;
}

bool has_avx2()
{
    static const bool yes = [] {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") != 0;
    }();
    return yes;
}

int row_vector(std::uint32_t* s, int width, std::uint8_t* d, const std::uint16_t* th, bool red_high, const std::uint32_t* clear)
{
    const std::uint32_t rgb = clear ? *clear : 0;
    int x = 0;
    if (has_avx2())
        x = clear ? row_avx2<true>(s, width, d, th, red_high, rgb) : row_avx2<false>(s, width, d, th, red_high, rgb);
    // The rest (at least 8 pixels) four at a time; x % 16 == 0 keeps the Bayer phase.
    s += x;
    d += 2 * x;
    width -= x;
    return x + (clear ? row_sse2<true>(s, width, d, th, red_high, rgb) : row_sse2<false>(s, width, d, th, red_high, rgb));
}

#else

using u16x8 = std::uint16_t __attribute__((vector_size(16)));
using u32x4 = std::uint32_t __attribute__((vector_size(16)));
using u32x8 = std::uint32_t __attribute__((vector_size(32)));

inline u16x8 levels(u16x8 v, std::uint16_t max, u16x8 threshold_plus_one)
{
    const u16x8 x = v * max + threshold_plus_one;
    return (x + (x >> 8)) >> 8;  // (x * 257) >> 16 for x < 2^14
}

inline u32x4 quad(u32x4 c, u16x8 t, bool red_high)
{
    const auto rb = reinterpret_cast<u32x4>(levels(reinterpret_cast<u16x8>(c & 0x00ff00ffu), 31, t));
    const auto g = reinterpret_cast<u32x4>(levels(reinterpret_cast<u16x8>((c >> 8) & 0xffu), 63, t));
    // rb = r5 << 16 | b5 and g = g6, so r5 << 11 is rb >> 5 (b5 < 32).
    if (red_high)
        return (rb >> 5) | (rb & 0x1fu) | (g << 5);
    return ((rb << 11) & 0xf800u) | (rb >> 16) | (g << 5);
}

int row_vector(std::uint32_t* s, int width, std::uint8_t* d, const std::uint16_t* th, bool red_high, const std::uint32_t* clear)
{
    const u16x8 t = {th[0], th[0], th[1], th[1], th[2], th[2], th[3], th[3]};
    int x = 0;
    for (; x + 8 <= width; x += 8) {
        u32x4 a, b;
        std::memcpy(&a, s + x, sizeof a);
        std::memcpy(&b, s + x + 4, sizeof b);
        if (clear) {
            const u32x4 fill = {*clear, *clear, *clear, *clear};
            std::memcpy(s + x, &fill, sizeof fill);
            std::memcpy(s + x + 4, &fill, sizeof fill);
        }
        const u32x8 both = __builtin_shufflevector(quad(a, t, red_high), quad(b, t, red_high), 0, 1, 2, 3, 4, 5, 6, 7);
        const u16x8 out = __builtin_convertvector(both, u16x8);
        std::memcpy(d + 2 * x, &out, sizeof out);
    }
    return x;
}

#endif

}  // namespace

void row_565(std::uint32_t* s, int width, std::uint8_t* d, const std::uint16_t threshold[4], bool red_high, const std::uint32_t* clear)
{
    const int done = row_vector(s, width, d, threshold, red_high, clear);
    tail(s, done, width, d, threshold, red_high, clear);
}

}  // namespace render::detail
