// Anti-aliased hairlines for the tile outlines: one pixel wide, drawn column by column (or row
// by row for steep segments), each step shared between the two pixels the line's centre falls
// between, in proportion to how near it is to each (the classic two-pixel scheme).
//
// An outline as a second, inset fill costs a whole extra polygon sweep per tile; a hairline
// costs two blended pixels per pixel of length.
#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <cmath>

#include "ads/draw_scene.h"

namespace ads {
namespace {

// Alpha a applied twice, 255 (1 - (1 - a/255)^2): one blend that gives what two give.
constexpr std::array<std::uint8_t, 256> twice_table = [] {
    std::array<std::uint8_t, 256> t{};
    for (int a = 0; a < 256; ++a) t[a] = static_cast<std::uint8_t>(255 - ((255 - a) * (255 - a) + 127) / 255);
    return t;
}();
constexpr std::array<std::uint8_t, 256> once_table = [] {
    std::array<std::uint8_t, 256> t{};
    for (int a = 0; a < 256; ++a) t[a] = static_cast<std::uint8_t>(a);
    return t;
}();

// dst * (255 - a) + src * a, over 255 and rounded ((x + 128) * 257 >> 16 is x / 255 rounded for
// x up to 255 * 255), in every channel at once: blue, red and green each in a 16-bit lane of one
// 64-bit word (255 * 255 + 383 fits a lane), one multiply for the target and one for the colour.
constexpr std::uint64_t lanes = 0x000000FF00FF00FFull;
constexpr std::uint64_t lane_half = 0x0000008000800080ull;
inline std::uint64_t spread(std::uint32_t x) { return (x & 0xFF00FF) | (std::uint64_t{x & 0xFF00} << 24); }
inline std::uint32_t blend_lanes(std::uint32_t dst, std::uint64_t src_spread, std::uint32_t a)
{
    std::uint64_t v = spread(dst) * (255 - a) + src_spread * a + lane_half;
    v = ((v + ((v >> 8) & lanes)) >> 8) & lanes;
    return static_cast<std::uint32_t>(v & 0xFF00FF) | static_cast<std::uint32_t>(v >> 24);
}

// The two pixels of a hairline step blended at once, each byte in a 16-bit lane of one 128-bit
// vector, with blend_lanes' arithmetic lane by lane: the same bytes. The unused top byte of
// each pixel is computed too and then set to 0, as blend_lanes leaves it. GCC's vector types
// compile to the target's SIMD (SSE2, NEON) or to plain code.
using u16x8 = std::uint16_t __attribute__((vector_size(16)));
using u8x8 = std::uint8_t __attribute__((vector_size(8)));
using u32x2 = std::uint32_t __attribute__((vector_size(8)));

inline u16x8 widen(std::uint32_t p0, std::uint32_t p1)
{
    return __builtin_convertvector(std::bit_cast<u8x8>(u32x2{p0, p1}), u16x8);
}

// dst over src with weights a0 (first pixel) and a1 (second), top bytes 0.
inline u8x8 blend_pair(u8x8 dst, u16x8 src, std::uint32_t a0, std::uint32_t a1)
{
    auto w0 = static_cast<std::uint16_t>(a0), w1 = static_cast<std::uint16_t>(a1);
    u16x8 w = {w0, w0, w0, w0, w1, w1, w1, w1};
    u16x8 v = __builtin_convertvector(dst, u16x8) * (255 - w) + src * w + 0x80;
    v = ((v + (v >> 8)) >> 8) & u16x8{0xFF, 0xFF, 0xFF, 0, 0xFF, 0xFF, 0xFF, 0};
    return __builtin_convertvector(v, u8x8);
}

// The pixels at p and p + across; side by side (across 1) they are one 8-byte load and store.
template <bool side_by_side>
inline void blend_step(std::uint32_t* p, std::ptrdiff_t across, u16x8 src, std::uint32_t a0, std::uint32_t a1)
{
    if constexpr (side_by_side) {
        u8x8 both;
        std::memcpy(&both, p, sizeof both);
        both = blend_pair(both, src, a0, a1);
        std::memcpy(p, &both, sizeof both);
    } else {
        u32x2 out = std::bit_cast<u32x2>(blend_pair(std::bit_cast<u8x8>(u32x2{p[0], p[across]}), src, a0, a1));
        p[0] = out[0];
        p[across] = out[1];
    }
}

struct canvas_ref {
    const render::image_view& t;
    std::uint32_t rgb;
    const std::uint8_t* alpha = once_table.data();
    std::uint64_t src = spread(rgb);
    u16x8 src_lanes = widen(rgb, rgb);

    // a in 0..255 (255: opaque); the blend is exact at 0 and 255.
    void plot(int x, int y, std::uint32_t a) const
    {
        if (static_cast<unsigned>(x) >= static_cast<unsigned>(t.width) ||
            static_cast<unsigned>(y) >= static_cast<unsigned>(t.height))
            return;
        std::uint32_t* px = t.row(y) + x;
        *px = blend_lanes(*px, src, alpha[a]);
    }
    // The blend at px; `mapped`: through the alpha table (a shared segment's), else a as it is.
    template <bool mapped>
    void plot_at(std::uint32_t* px, std::uint32_t a) const { *px = blend_lanes(*px, src, mapped ? alpha[a] : a); }
};

// floor and ceil of a finite coordinate far inside the int64 range, without a library call.
inline std::int64_t floor_int(double v)
{
    auto t = static_cast<std::int64_t>(v);
    return t - (static_cast<double>(t) > v);
}
inline double ceil_of(double v) { return static_cast<double>(-floor_int(-v)); }

// The steps i in [from, end) of one segment, m the minor coordinate in 16.16: each splits
// 255 between the pixel rows (or columns) m >> 16 and the next.
template <bool steep>
void steps_checked(const canvas_ref& c, int from, int end, std::int64_t m, std::int64_t dm)
{
    for (int i = from; i < end; ++i, m += dm) {
        int j = static_cast<int>(m >> 16);
        auto below = static_cast<std::uint32_t>((m & 0xFFFF) * 255 >> 16);
        c.plot(steep ? j : i, steep ? i : j, 255 - below);
        c.plot(steep ? j + 1 : i, steep ? i : j + 1, below);
    }
}

// The same for a segment whose pixels are all inside the target: the two pixels of a step are
// `across` apart (the next row or the next column) and found from the first pixel's address.
template <bool steep, bool mapped>
void steps_inside(const canvas_ref& c, int from, int end, std::int64_t m, std::int64_t dm)
{
    const std::ptrdiff_t stride = c.t.stride;
    const std::ptrdiff_t along = steep ? stride : 1, across = steep ? 1 : stride;
    std::uint32_t* origin = c.t.pixels;
    for (int i = from; i < end; ++i, m += dm) {
        std::uint32_t* px = origin + i * along + (m >> 16) * across;
        auto below = static_cast<std::uint32_t>((m & 0xFFFF) * 255 >> 16);
        std::uint32_t a0 = 255 - below, a1 = below;
        if (mapped) a0 = c.alpha[a0], a1 = c.alpha[a1];
        blend_step<steep>(px, across, c.src_lanes, a0, a1);
    }
}

// The segment from a to b (pixel coordinates, pixel (i, j) covering [i, i+1) x [j, j+1)): at
// each pixel centre i + 1/2 of the major axis in [a, b), the line's minor coordinate m - 1/2
// (kept in 16.16 fixed point, stepping by the slope) splits 255 between rows floor and
// floor + 1. Segments that stay inside the target skip the per-pixel clipping.
void segment(const canvas_ref& c, double ax, double ay, double bx, double by)
{
    bool steep = std::fabs(by - ay) > std::fabs(bx - ax);
    if (steep) std::swap(ax, ay), std::swap(bx, by);
    if (ax > bx) std::swap(ax, bx), std::swap(ay, by);
    double major_end = steep ? c.t.height : c.t.width, minor_end = steep ? c.t.width : c.t.height;
    double from = std::max(ceil_of(ax - 0.5), 0.0), to = std::min(ceil_of(bx - 0.5), major_end);  // finite: no NaN rules
    if (!(to > from)) return;
    double slope = (by - ay) / (bx - ax);
    double first = ay + (from + 0.5 - ax) * slope - 0.5;
    double last = first + (to - 1 - from) * slope;
    if (!(std::fabs(first) < 4 * minor_end + 1e4) || !(std::fabs(last) < 4 * minor_end + 1e4)) return;  // far off
    constexpr double one = 65536;
    std::int64_t m = floor_int(first * one);
    auto dm = static_cast<std::int64_t>(slope * one + (slope < 0 ? -0.5 : 0.5));
    int i0 = static_cast<int>(from), i1 = static_cast<int>(to);
    bool inside = std::min(first, last) >= 1 && std::max(first, last) + 2 < minor_end;
    bool mapped = c.alpha != once_table.data();  // the once table is the identity
    if (!inside) steep ? steps_checked<true>(c, i0, i1, m, dm) : steps_checked<false>(c, i0, i1, m, dm);
    else if (steep) mapped ? steps_inside<true, true>(c, i0, i1, m, dm) : steps_inside<true, false>(c, i0, i1, m, dm);
    else mapped ? steps_inside<false, true>(c, i0, i1, m, dm) : steps_inside<false, false>(c, i0, i1, m, dm);
}

}  // namespace

namespace {

std::uint64_t packed(const render::point& q)
{
    return std::uint64_t{static_cast<std::uint32_t>(q.x.raw)} << 32 | static_cast<std::uint32_t>(q.y.raw);
}

// The slot of the segment with ends (a, b) (either order), made if new; the table holds at most
// half as many segments as slots.
std::uint32_t slot_for(segment_table& t, std::uint64_t a, std::uint64_t b)
{
    if (b < a) std::swap(a, b);
    std::uint64_t h = (a * 0x9E3779B97F4A7C15ull) ^ (b * 0xC2B2AE3D27D4EB4Full);
    std::size_t mask = t.slots.size() - 1;
    for (std::size_t i = (h ^ (h >> 29)) & mask;; i = (i + 1) & mask) {
        segment_table::slot& s = t.slots[i];
        if (s.first < 0 || (s.a == a && s.b == b)) {
            s.a = a, s.b = b;
            return static_cast<std::uint32_t>(i);
        }
    }
}

}  // namespace

void hairline_outlines(render::painter& p, const std::vector<render::point>& points,
                       const std::vector<std::pair<std::size_t, std::uint32_t>>& ends, segment_table& table)
{
    std::size_t size = 64;
    while (size < 2 * points.size()) size *= 2;
    // The table is left empty after each call (only the slots used are emptied again below),
    // so it is made afresh only when its size changes.
    if (table.slots.size() != size) table.slots.assign(size, {});
    table.slot_of.resize(points.size());
    constexpr std::uint32_t one = 1u << 24;
    std::size_t from = 0;
    for (auto [end, rgb] : ends) {
        for (std::size_t k = from; k < end; ++k) {
            std::size_t next = k + 1 < end ? k + 1 : from;
            std::uint32_t i = slot_for(table, packed(points[k]), packed(points[next]));
            segment_table::slot& s = table.slots[i];
            if (s.first < 0) s.first = static_cast<std::int32_t>(k), s.rgb_count = rgb & 0xFFFFFF;
            else s.mixed = s.mixed || (s.rgb_count & 0xFFFFFF) != (rgb & 0xFFFFFF);
            if (s.rgb_count < 0xFF000000u) s.rgb_count += one;
            table.slot_of[k] = i;
        }
        from = end;
    }
    from = 0;
    for (auto [end, rgb] : ends) {
        canvas_ref once{p.target(), rgb & 0xFFFFFF}, twice{p.target(), rgb & 0xFFFFFF, twice_table.data()};
        for (std::size_t k = from; k < end; ++k) {
            const segment_table::slot& s = table.slots[table.slot_of[k]];
            bool shared = (s.rgb_count >> 24) == 2 && !s.mixed;
            if (shared && s.first != static_cast<std::int32_t>(k)) continue;  // drawn with the first
            const render::point &a = points[k], &b = points[k + 1 < end ? k + 1 : from];
            segment(shared ? twice : once, a.x.to_double(), a.y.to_double(), b.x.to_double(), b.y.to_double());
        }
        from = end;
    }
    for (std::size_t k = 0; k < from; ++k) table.slots[table.slot_of[k]] = {};
}

void hairline_loop(render::painter& p, std::span<const render::point> poly, std::uint32_t rgb)
{
    canvas_ref c{p.target(), rgb & 0xFFFFFF};
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const render::point &a = poly[i], &b = poly[(i + 1) % poly.size()];
        segment(c, a.x.to_double(), a.y.to_double(), b.x.to_double(), b.y.to_double());
    }
}

}  // namespace ads
