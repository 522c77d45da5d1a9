// Golden frames: scenes drawn headless, passed through every pixel format
// (odd sizes, padded strides, dithering) and compared with committed PNGs.
//
// Tolerance: every channel of every pixel within 3 of the reference (room
// for libm differences in the last bits of flattened curves, nothing more).
// A failing comparison writes <name>_actual.png and <name>_diff.png (the
// difference times 16) into build/golden-failures/.
//
// Regenerate after an intended change of the picture with
//     RH_UPDATE_GOLDEN=1 build/relhell-tests --gtest_filter='RenderGolden*'
// which rewrites fixedpoint-tests/golden/*.png and fixedpoint-tests/render_demo.png
// (then look at them before committing).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "../platform/png.h"
#include "render/convert.h"
#include "render/font.h"
#include "render/painter.h"

namespace {

using render::colour;
using render::fixed;
using render::pixel_format;
using render::pt;

constexpr int tolerance = 3;

std::filesystem::path test_dir() { return std::filesystem::path(__FILE__).parent_path(); }

bool updating()
{
    const char* v = std::getenv("RH_UPDATE_GOLDEN");
    return v && *v && std::string(v) != "0";
}

// The picture a screen of `format` shows: through the format's bytes (rows
// padded to an odd stride) and back.
render::canvas through_format(const render::canvas& c, pixel_format f)
{
    const int bpp = render::bytes_per_pixel(f);
    const std::size_t stride = static_cast<std::size_t>(c.width() * bpp + 3 * bpp);
    std::vector<std::uint8_t> screen(stride * static_cast<std::size_t>(c.height()));
    render::canvas copy = c;
    render::convert(copy.view(), f, screen.data(), stride, bpp == 2);
    render::canvas back(c.width(), c.height());
    render::unpack(screen.data(), stride, f, back.view());
    return back;
}

void compare_with_golden(const render::canvas& got, const std::string& name, const std::filesystem::path& golden)
{
    std::string error;
    if (updating()) {
        ASSERT_TRUE(platform::write_png(golden.string(), const_cast<render::canvas&>(got).view(), error)) << error;
        std::printf("updated %s\n", golden.string().c_str());
        return;
    }
    render::canvas want;
    ASSERT_TRUE(platform::read_png(golden.string(), want, error)) << error << " (regenerate with RH_UPDATE_GOLDEN=1)";
    ASSERT_EQ(want.width(), got.width());
    ASSERT_EQ(want.height(), got.height());
    render::canvas diff(got.width(), got.height());
    int bad = 0, worst = 0;
    for (int y = 0; y < got.height(); ++y) {
        for (int x = 0; x < got.width(); ++x) {
            std::uint32_t d = 0;
            int pixel_worst = 0;
            for (int shift : {16, 8, 0}) {
                const int e = std::abs(static_cast<int>(got.row(y)[x] >> shift & 255) - static_cast<int>(want.row(y)[x] >> shift & 255));
                pixel_worst = std::max(pixel_worst, e);
                d |= static_cast<std::uint32_t>(std::min(255, e * 16)) << shift;
            }
            diff.row(y)[x] = d;
            worst = std::max(worst, pixel_worst);
            bad += pixel_worst > tolerance;
        }
    }
    if (bad) {
        const std::filesystem::path out = "build/golden-failures";
        std::filesystem::create_directories(out);
        platform::write_png((out / (name + "_actual.png")).string(), const_cast<render::canvas&>(got).view(), error);
        platform::write_png((out / (name + "_diff.png")).string(), diff.view(), error);
    }
    EXPECT_EQ(bad, 0) << name << ": " << bad << " pixels differ by more than " << tolerance << " (worst " << worst
                      << "); see build/golden-failures/" << name << "_actual.png and _diff.png";
}

// A straight line of the Poincare disk (centre c, radius R) between boundary
// angles a and b: the arc of the circle orthogonal to the rim, centred on the
// bisector at distance R / cos(d/2) with radius R tan(d/2), d = b - a.
void geodesic(render::painter& p, double cx, double cy, double R, double a, double b, double width, colour c)
{
    const double d = b - a, mid = 0.5 * (a + b);
    const double dist = R / std::cos(d / 2), r = R * std::tan(d / 2);
    const double ox = cx + dist * std::cos(mid), oy = cy + dist * std::sin(mid);
    // The arc inside the disk spans pi - d around its own centre, facing the disk centre.
    const double facing = mid + M_PI, half = 0.5 * (M_PI - d);
    p.arc(pt(ox, oy), fixed::from_double(r), facing - half, facing + half, fixed::from_double(width), c);
}

// The demonstration scene, scaled to a w x h panel: a Poincare disk with
// geodesics and a tiling, a ship, bullets, stars, strokes and text.
void draw_demo(render::painter& p, int w, int h, const char* label)
{
    for (int y = 0; y < h; ++y)
        p.fill_rect(0, y, w, 1, {static_cast<std::uint32_t>(0x08 + y * 0x18 / h) << 16 | static_cast<std::uint32_t>(0x0c + y * 0x10 / h) << 8 | 0x20, 255});
    const double s = std::min(w, h) / 300.0;
    const double cx = w * 0.36, cy = h * 0.52, R = 128 * s;
    p.fill_circle(pt(cx, cy), fixed::from_double(R), {0x101c3a, 255});
    // Heptagonal-looking tiling: translucent triangles fanning out.
    for (int k = 0; k < 7; ++k) {
        const double a0 = 2 * M_PI * k / 7, a1 = 2 * M_PI * (k + 1) / 7;
        const render::point tri[3] = {pt(cx, cy), pt(cx + 0.55 * R * std::cos(a0), cy + 0.55 * R * std::sin(a0)),
                                      pt(cx + 0.55 * R * std::cos(a1), cy + 0.55 * R * std::sin(a1))};
        p.fill_polygon(tri, {k % 2 ? 0x2a5caau : 0x1d3f7au, 200});
    }
    for (int k = 0; k < 7; ++k) {
        const double a = 2 * M_PI * k / 7 + 0.2;
        geodesic(p, cx, cy, R, a, a + 2.1, 1.6 * s, {0x7fd4ff, 230});
        geodesic(p, cx, cy, R, a + 0.3, a + 0.9, 1.0 * s, {0xffb347, 200});
    }
    p.stroke_circle(pt(cx, cy), fixed::from_double(R), fixed::from_double(2.5 * s), {0xd8e6ff, 255});
    // The ship: a concave arrow with an even-odd cockpit hole.
    const double sx = cx + 20 * s, sy = cy - 8 * s;
    const render::point hull[] = {pt(sx + 16 * s, sy), pt(sx - 10 * s, sy - 10 * s), pt(sx - 4 * s, sy), pt(sx - 10 * s, sy + 10 * s)};
    const render::point cockpit[] = {pt(sx + 6 * s, sy), pt(sx - 1 * s, sy - 2.5 * s), pt(sx - 1 * s, sy + 2.5 * s)};
    const std::span<const render::point> ship[] = {hull, cockpit};
    p.fill_contours(ship, {0xf2f2f2, 255}, render::fill_rule::even_odd);
    p.polyline(hull, fixed::from_double(1.2 * s), {0x50ff9a, 255}, true);
    // Bullets on a ring and an exhaust trail.
    for (int k = 0; k < 24; ++k) {
        const double a = 2 * M_PI * k / 24;
        p.fill_circle(pt(cx + 70 * s * std::cos(a), cy + 70 * s * std::sin(a)), fixed::from_double((1.5 + k % 3) * s), {0xff4f6d, 220});
    }
    std::vector<render::point> trail;
    for (int k = 0; k < 12; ++k)
        trail.push_back(pt(sx - 12 * s - k * 6 * s, sy + 6 * s * std::sin(k * 0.7)));
    p.polyline(trail, fixed::from_double(3 * s), {0xffd166, 120});
    // A star with a glow of translucent discs; a disc of radius 10^7 whose
    // rim crosses the bottom-right corner.
    const double gx = w * 0.82, gy = h * 0.3;
    for (int k = 5; k >= 1; --k)
        p.fill_circle(pt(gx, gy), fixed::from_double(k * 6 * s), {0xfff3b0, static_cast<std::uint8_t>(40 + (5 - k) * 30)});
    const double far = 1e7;
    p.fill_circle(pt(w + far * 0.7071 - 30 * s, h + far * 0.7071 - 30 * s), fixed::from_double(far), {0x663399, 180});
    p.arc(pt(w * 0.5, -far + h * 0.08), fixed::from_double(far), 0, 2 * M_PI, fixed::from_double(2), {0x7fd4ff, 255});
    const render::font& f = render::builtin_font();
    const int big = std::max(1, static_cast<int>(2 * s)), small = std::max(1, static_cast<int>(s));
    render::draw_text(p, f, static_cast<int>(w * 0.66), static_cast<int>(h * 0.52), "Relative\nHell", {0xffffff, 255}, big);
    render::draw_text(p, f, static_cast<int>(w * 0.66), static_cast<int>(h * 0.52) + 44 * big, label, {0x9fe870, 255}, small);
    render::draw_text(p, f, 4, h - f.height() - 2, "t=12.5 \xc2\xb1 0.01  v=0.87c", {0xc0c8ff, 200}, 1);
}

struct scene {
    const char* name;
    int width, height, stride;
    void (*draw)(render::painter&, int, int);
};

void draw_shapes(render::painter& p, int w, int h)
{
    p.clear(0x202428);
    const render::point concave[] = {pt(5.3, 4.1), pt(60.7, 10.2), pt(30.2, 22.9), pt(58.1, 50.4), pt(8.8, 44.6)};
    p.fill_polygon(concave, {0x3399ff, 255});
    const render::point outer[] = {pt(70.5, 6.5), pt(120.25, 8.75), pt(116, 56), pt(72, 52)};
    const render::point inner[] = {pt(84, 20), pt(104, 22), pt(100, 40), pt(86, 38)};
    const std::span<const render::point> ring[] = {outer, inner};
    p.fill_contours(ring, {0xffaa33, 255}, render::fill_rule::even_odd);
    p.fill_circle(pt(140.4, 30.3), fixed::from_double(17.7), {0x66dd66, 160});
    p.stroke_circle(pt(140.4, 30.3), fixed::from_double(12.2), fixed::from_double(2.5), {0xffffff, 255});
    p.arc(pt(40, 80), fixed::from_double(30), -2.8, -0.4, fixed::from_double(4), {0xff5577, 220});
    const render::point zig[] = {pt(70, 90), pt(85, 66), pt(100, 90), pt(115, 66), pt(130, 90)};
    p.polyline(zig, fixed::from_double(3.3), {0xeeee55, 200});
    for (int i = 0; i < 8; ++i)
        p.line(pt(135 + i * 3.1, 62), pt(150 + i * 1.3, 94), fixed::from_double(0.4 + 0.4 * i), {0xaaccff, 255});
    p.fill_rect(w - 9, h - 9, 20, 20, {0xff00ff, 128});
}

void draw_text_scene(render::painter& p, int, int)
{
    p.clear(0x000814);
    const render::font& f = render::builtin_font();
    render::draw_text(p, f, 3, 2, "Ship 1.0c \xe2\x86\x92 AdS", {0xffffff, 255}, 1);
    render::draw_text(p, f, 3, 24, "x2", {0xffd166, 255}, 2);
    render::draw_text(p, f, 50, 20, "x3", {0x06d6a0, 180}, 3);
    render::draw_text(p, f, 150, 30, "clip", {0xef476f, 255}, 2);
}

void draw_far_scene(render::painter& p, int w, int h)
{
    p.clear(0x101010);
    // Near the Poincare rim: circles of radius ~10^7 through the canvas and
    // polygons with vertices ten million pixels away.
    p.arc(pt(w / 2.0, 1e7 + 20), fixed::from_double(1e7), -M_PI, 0, fixed::from_double(3), {0x7fd4ff, 255});
    p.fill_circle(pt(-1e7 + 30, h / 2.0), fixed::from_double(1e7), {0x334455, 200});
    const render::point sliver[] = {pt(w * 0.6, h * 0.7), pt(1e7, -3e6), pt(1e7, -2.9e6)};
    p.fill_polygon(sliver, {0xffaa00, 255});
    const render::point cover[] = {pt(-1.5e7, 1.5e7), pt(1.5e7, 1.5e7), pt(w * 0.5, h * 0.85)};
    p.fill_polygon(cover, {0x22aa55, 140});
}

const scene scenes[] = {
    {"shapes", 161, 97, 167, draw_shapes},
    {"text", 203, 77, 203, draw_text_scene},
    {"far", 127, 95, 130, draw_far_scene},
};

TEST(RenderGolden, ScenesInEveryFormat)
{
    for (const scene& s : scenes) {
        render::canvas c(s.width, s.height, s.stride);
        render::painter p(c.view());
        s.draw(p, s.width, s.height);
        for (pixel_format f : {pixel_format::xrgb8888, pixel_format::xbgr8888, pixel_format::rgb565, pixel_format::bgr565}) {
            const std::string name = std::string(s.name) + "_" + render::format_name(f);
            compare_with_golden(through_format(c, f), name, test_dir() / "golden" / (name + ".png"));
        }
    }
}

// The demonstration picture of the README: the scene in all four formats
// side by side (16-bit ones dithered), itself kept as a golden frame.
TEST(RenderGolden, DemonstrationScene)
{
    const int pw = 480, ph = 300;
    render::canvas demo(2 * pw, 2 * ph);
    int i = 0;
    for (pixel_format f : {pixel_format::xrgb8888, pixel_format::xbgr8888, pixel_format::rgb565, pixel_format::bgr565}) {
        render::canvas panel(pw, ph);
        render::painter p(panel.view());
        const std::string label = std::string(render::format_name(f)) + (render::bytes_per_pixel(f) == 2 ? " dithered" : "");
        draw_demo(p, pw, ph, label.c_str());
        const render::canvas shown = through_format(panel, f);
        for (int y = 0; y < ph; ++y)
            for (int x = 0; x < pw; ++x)
                demo.row((i / 2) * ph + y)[(i % 2) * pw + x] = shown.row(y)[x];
        ++i;
    }
    compare_with_golden(demo, "render_demo", test_dir() / "render_demo.png");
}

}  // namespace
