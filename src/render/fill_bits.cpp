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

#include <bit>
#include <cstring>

// RH_PORTABLE_BITS builds only the portable loop, as on other processors.
#if defined(__x86_64__) && !defined(RH_PORTABLE_BITS)
#define RH_X86_BIT_LOOPS 1
#include <immintrin.h>
#endif

namespace render::detail {

namespace {

// The first `count` < 64 bits of the row from `bits`, as a word whose bit k
// is bit k of the row there; reads only the bytes holding them.
std::uint64_t tail_bits(const std::uint8_t* bits, int count)
{
    std::uint64_t v = 0;
    for (int i = 0; i < (count + 7) / 8; ++i)
        v |= std::uint64_t{bits[i]} << (8 * i);
    return v & ((std::uint64_t{1} << count) - 1);
}

// 32 bits of the row from b: one load on a little-endian processor.
std::uint32_t word32(const std::uint8_t* b)
{
    std::uint32_t v;
    std::memcpy(&v, b, sizeof v);
    return std::endian::native == std::endian::big ? __builtin_bswap32(v) : v;
}

using u32x4 = std::uint32_t __attribute__((vector_size(16)));

// Pixels p[0..3] from bits k..k+3 of the word broadcast in w.
inline void select4(std::uint32_t* p, u32x4 w, int k, u32x4 colour)
{
    const u32x4 bit = u32x4{1, 2, 4, 8} << k;
    const auto m = reinterpret_cast<u32x4>((w & bit) == bit);
    u32x4 q;
    std::memcpy(&q, p, sizeof q);
    q = (q & ~m) | (colour & m);
    std::memcpy(p, &q, sizeof q);
}

void fill_portable(std::uint32_t* p, const std::uint8_t* bits, int length, std::uint32_t rgb)
{
    const u32x4 colour = {rgb, rgb, rgb, rgb};
    const int whole = length / 32;
    for (int n = 0; n < whole; ++n, bits += 4, p += 32) {
        const std::uint32_t word = word32(bits);
        if (word == 0)
            continue;
        const u32x4 w = {word, word, word, word};
        for (int k = 0; k < 32; k += 4)
            select4(p + k, w, k, colour);
    }
    for (std::uint64_t rest = tail_bits(bits, length % 32); rest; rest &= rest - 1)
        p[__builtin_ctzll(rest)] = rgb;
}

#ifdef RH_X86_BIT_LOOPS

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
        store32_avx2(p, static_cast<std::uint32_t>(tail_bits(bits, rest)), rest, colour);
}

std::uint64_t word64(const std::uint8_t* b)
{
    std::uint64_t v;
    std::memcpy(&v, b, sizeof v);
    return v;
}

__attribute__((target("avx512f"))) inline void store64_avx512(std::uint32_t* p, std::uint64_t word, int length, __m512i colour)
{
    for (int j = 0; j < 4 && 16 * j < length; ++j)
        _mm512_mask_storeu_epi32(p + 16 * j, static_cast<__mmask16>(word >> (16 * j)), colour);
}

__attribute__((target("avx512f"))) void fill_avx512(std::uint32_t* p, const std::uint8_t* bits, int length, std::uint32_t rgb)
{
    const __m512i colour = _mm512_set1_epi32(static_cast<int>(rgb));
    const int whole = length / 64;
    for (int n = 0; n < whole; ++n, bits += 8, p += 64)
        if (const std::uint64_t word = word64(bits))
            store64_avx512(p, word, 64, colour);
    if (const int rest = length % 64)
        store64_avx512(p, tail_bits(bits, rest), rest, colour);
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
#ifdef RH_X86_BIT_LOOPS
    static const bool avx2 = cpu_has(bit_loop::avx2), avx512 = cpu_has(bit_loop::avx512);
    return loop == bit_loop::avx2 ? avx2 : avx512;
#else
    return false;
#endif
}

void fill_bit_row(bit_loop loop, std::uint32_t* p, const std::uint8_t* bits, int length, std::uint32_t rgb)
{
#ifdef RH_X86_BIT_LOOPS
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
