// Opaque pixels from a row of bits, written by masked stores where the
// processor has them.
//
// AVX-512: each 16 bits of the row are directly the mask of a 16-pixel
// store (bit k of a mask is lane k, the row's order), one instruction per
// 16 pixels. AVX2: 32 bits are broadcast to eight lanes and shifted so that
// lane k of group j has bit 8j + k on top, the lane mask of an eight-pixel
// masked store (vpmaskmovd). Masked
// stores neither read nor write the lanes left out, so no pixel past the
// row is touched. Portable (the Pi's NEON, any other processor): the
// compiler's vector extensions make the same lane masks four pixels at a
// time and select between the pixel and the colour.
//
// A run of 32 (64 with AVX-512) clear bits costs one test: text rows are
// mostly background.
#include "render/fill_bits.h"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace render::detail {

namespace {

// `count` bytes of the row from `bits` as one word, little-endian (bit k of
// the word is bit k of the row from there); count <= 8.
std::uint64_t load_bits(const std::uint8_t* bits, int count)
{
    std::uint64_t v = 0;
    for (int i = 0; i < count; ++i)
        v |= std::uint64_t{bits[i]} << (8 * i);
    return v;
}

// The bits [from, length) of the row as a word (at most `width` of them),
// bits at and past `length` cleared.
std::uint64_t tail_bits(const std::uint8_t* bits, int from, int length, int width)
{
    const int left = length - from < width ? length - from : width;
    const std::uint64_t v = load_bits(bits + from / 8, (left + 7) / 8);
    return left == 64 ? v : v & ((std::uint64_t{1} << left) - 1);
}

std::uint32_t word32(const std::uint8_t* b)
{
    return std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8 | std::uint32_t{b[2]} << 16 | std::uint32_t{b[3]} << 24;
}

using u32x4 = std::uint32_t __attribute__((vector_size(16)));

// Four pixels from four bits of `word` (from bit `shift`).
inline void select4(std::uint32_t* p, std::uint32_t word, int shift, u32x4 colour)
{
    const u32x4 lane_bits = {1, 2, 4, 8};
    const u32x4 w = {word >> shift, word >> shift, word >> shift, word >> shift};
    const auto m = reinterpret_cast<u32x4>((w & lane_bits) == lane_bits);
    u32x4 q;
    __builtin_memcpy(&q, p, sizeof q);
    q = (q & ~m) | (colour & m);
    __builtin_memcpy(p, &q, sizeof q);
}

void fill_portable(std::uint32_t* p, const std::uint8_t* bits, int length, std::uint32_t rgb)
{
    const u32x4 colour = {rgb, rgb, rgb, rgb};
    int i = 0;
    for (; i + 32 <= length; i += 32) {
        const std::uint32_t word = word32(bits + i / 8);
        if (word == 0)
            continue;
        for (int k = 0; k < 32; k += 4)
            select4(p + i + k, word, k, colour);
    }
    for (std::uint64_t rest = i < length ? tail_bits(bits, i, length, 32) : 0; rest; rest &= rest - 1)
        p[i + __builtin_ctzll(rest)] = rgb;
}

#if defined(__x86_64__)

// vpmaskmovd reads only the top bit of each lane's mask, so lane k of group
// j needs bit 8j + k of the word there: a shift left by 31 - 8j - k.
__attribute__((target("avx2"))) inline void store32_avx2(std::uint32_t* p, std::uint32_t word, int length, __m256i colour)
{
    const __m256i w = _mm256_set1_epi32(static_cast<int>(word));
    const __m256i first = _mm256_setr_epi32(31, 30, 29, 28, 27, 26, 25, 24);
    for (int j = 0; j < 4 && 8 * j < length; ++j) {
        const __m256i mask = _mm256_sllv_epi32(w, _mm256_sub_epi32(first, _mm256_set1_epi32(8 * j)));
        _mm256_maskstore_epi32(reinterpret_cast<int*>(p + 8 * j), mask, colour);
    }
}

__attribute__((target("avx2"))) void fill_avx2(std::uint32_t* p, const std::uint8_t* bits, int length, std::uint32_t rgb)
{
    const __m256i colour = _mm256_set1_epi32(static_cast<int>(rgb));
    const int whole = length / 32;
    for (int n = 0; n < whole; ++n, bits += 4, p += 32)
        if (const std::uint32_t word = word32(bits))
            store32_avx2(p, word, 32, colour);
    if (const int rest = length % 32)
        store32_avx2(p, static_cast<std::uint32_t>(tail_bits(bits, 0, rest, 32)), rest, colour);
}

__attribute__((target("avx512f"))) inline void store64_avx512(std::uint32_t* p, std::uint64_t word, int length, __m512i colour)
{
    for (int j = 0; j < 4 && 16 * j < length; ++j)
        _mm512_mask_storeu_epi32(p + 16 * j, static_cast<__mmask16>(word >> (16 * j)), colour);
}

__attribute__((target("avx512f"))) void fill_avx512(std::uint32_t* p, const std::uint8_t* bits, int length, std::uint32_t rgb)
{
    const __m512i colour = _mm512_set1_epi32(static_cast<int>(rgb));
    int i = 0;
    for (; i + 64 <= length; i += 64)
        if (const std::uint64_t word = load_bits(bits + i / 8, 8))
            store64_avx512(p + i, word, 64, colour);
    if (i < length)
        store64_avx512(p + i, tail_bits(bits, i, length, 64), length - i, colour);
}

bool cpu_has(bit_loop loop)
{
    __builtin_cpu_init();
    return loop == bit_loop::avx2 ? __builtin_cpu_supports("avx2") != 0 : __builtin_cpu_supports("avx512f") != 0;
}

#endif

// The fastest loop of this processor, chosen once.
bit_loop best_loop()
{
    static const bit_loop best = has_bit_loop(bit_loop::avx512) ? bit_loop::avx512
                                 : has_bit_loop(bit_loop::avx2) ? bit_loop::avx2
                                                                : bit_loop::portable;
    return best;
}

}  // namespace

bool has_bit_loop(bit_loop loop)
{
    if (loop == bit_loop::portable)
        return true;
#if defined(__x86_64__)
    static const bool avx2 = cpu_has(bit_loop::avx2), avx512 = cpu_has(bit_loop::avx512);
    return loop == bit_loop::avx2 ? avx2 : avx512;
#else
    return false;
#endif
}

void fill_bit_row(bit_loop loop, std::uint32_t* p, const std::uint8_t* bits, int length, std::uint32_t rgb)
{
#if defined(__x86_64__)
    if (loop == bit_loop::avx512)
        return fill_avx512(p, bits, length, rgb);
    if (loop == bit_loop::avx2)
        return fill_avx2(p, bits, length, rgb);
#endif
    (void)loop;
    fill_portable(p, bits, length, rgb);
}

void fill_bit_row(std::uint32_t* p, const std::uint8_t* bits, int length, std::uint32_t rgb)
{
    fill_bit_row(best_loop(), p, bits, length, rgb);
}

}  // namespace render::detail
