// make bench, renderer part: frame clear+convert, polygons, segments and text
// at 1280x720 and 1920x1080 in XRGB8888 and RGB565, each as a median of
// repeated runs and as a ratio to a plain memcpy of a frame measured here.
#include <algorithm>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "render/convert.h"
#include "render/font.h"
#include "render/painter.h"

namespace {

// Process CPU time: time stolen by other load on a shared machine does not
// count against either the work or the memcpy reference.
double cpu_ms() { return 1000.0 * static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

double median_ms(int runs, const std::function<void()>& work)
{
    std::vector<double> t;
    work();  // warm caches and scratch buffers
    for (int i = 0; i < runs; ++i) {
        // Repeat short work until the clock's resolution is negligible.
        int reps = 0;
        const double start = cpu_ms();
        double now = start;
        do {
            work();
            ++reps;
            now = cpu_ms();
        } while (now - start < 2.0);
        t.push_back((now - start) / reps);
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

struct scene {
    std::vector<std::vector<render::point>> polygons;
    std::vector<render::colour> polygon_colours;
    std::vector<render::point> segments;  // pairs
    std::vector<render::fixed> widths;
    std::vector<std::string> lines;
};

// 500 star-shaped polygons (3..9 vertices, radius 6..40 px, half of them
// translucent), 2000 segments of 4..60 px and 1..3 px width, 100 lines of
// 60 characters: a busy frame of the game.
scene make_scene(int w, int h)
{
    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> u(0, 1);
    scene s;
    for (int i = 0; i < 500; ++i) {
        const double cx = u(rng) * w, cy = u(rng) * h, r = 6 + u(rng) * 34;
        const int n = 3 + static_cast<int>(u(rng) * 7);
        std::vector<render::point> poly;
        for (int k = 0; k < n; ++k) {
            const double a = 2 * M_PI * (k + 0.8 * u(rng)) / n, rr = r * (0.6 + 0.4 * u(rng));
            poly.push_back(render::pt(cx + rr * std::cos(a), cy + rr * std::sin(a)));
        }
        s.polygons.push_back(poly);
        s.polygon_colours.push_back({static_cast<std::uint32_t>(rng()) & 0xffffffu, static_cast<std::uint8_t>(i % 2 ? 255 : 160)});
    }
    for (int i = 0; i < 2000; ++i) {
        const double x = u(rng) * w, y = u(rng) * h, a = u(rng) * 2 * M_PI, len = 4 + u(rng) * 56;
        s.segments.push_back(render::pt(x, y));
        s.segments.push_back(render::pt(x + len * std::cos(a), y + len * std::sin(a)));
        s.widths.push_back(render::fixed::from_double(1 + 2 * u(rng)));
    }
    for (int i = 0; i < 100; ++i)
        s.lines.push_back("Relative Hell t=" + std::to_string(i * 37) + " proper time, dilation 1.0" + std::to_string(i) +
                          " lightcone ok");
    return s;
}

void draw_polygons(render::painter& p, const scene& s)
{
    for (std::size_t i = 0; i < s.polygons.size(); ++i)
        p.fill_polygon(s.polygons[i], s.polygon_colours[i]);
}

void draw_segments(render::painter& p, const scene& s)
{
    for (std::size_t i = 0; i < s.widths.size(); ++i)
        p.line(s.segments[2 * i], s.segments[2 * i + 1], s.widths[i], {0x40e0ff, 255});
}

void draw_text_lines(render::painter& p, const scene& s, int h)
{
    const render::font& f = render::builtin_font();
    for (std::size_t i = 0; i < s.lines.size(); ++i)
        render::draw_text(p, f, 4 + static_cast<int>(i % 3) * 200, static_cast<int>(i * 7) % (h - 20), s.lines[i], {0xffffff, 255});
}

// The two references every figure is divided by.
struct references {
    double cached;     // memcpy of one frame between two buffers that stay in the cache
    double streaming;  // memcpy of frames through buffers larger than the last-level cache
};

void row(const char* what, double ms, const references& ref)
{
    std::printf("  %-42s %8.3f ms  %6.2fx cached  %5.2fx memory\n", what, ms, ms / ref.cached, ms / ref.streaming);
}

// Frames copied one after another through a ring of `ring_bytes` on each
// side, the way a present streams a frame to a framebuffer nobody has read:
// with rings well beyond the last-level cache every copy comes from and goes
// to memory. Each measurement copies one frame (the next of the ring).
double streaming_copy_ms(std::size_t frame_bytes, std::size_t ring_bytes, int runs)
{
    const std::size_t frames = std::max<std::size_t>(2, ring_bytes / frame_bytes);
    std::vector<std::uint8_t> src(frames * frame_bytes, 1), dst(frames * frame_bytes, 2);
    std::size_t next = 0;
    return median_ms(runs, [&] {
        std::memcpy(dst.data() + next * frame_bytes, src.data() + next * frame_bytes, frame_bytes);
        src[next * frame_bytes + frame_bytes / 2] ^= dst[next * frame_bytes + frame_bytes / 3];  // keep the copy observable
        next = (next + 1) % frames;
    });
}

// 128 MiB each way: the copy rate here falls from ~17 GB/s with an 8 MiB
// ring to 5-6 GB/s from 32 MiB on (the L3 one core reaches), and stays there.
constexpr std::size_t ring_bytes = std::size_t{128} << 20;

void bench_size(int w, int h, int runs)
{
    render::canvas frame(w, h);
    render::painter p(frame.view());
    const scene s = make_scene(w, h);
    // The same polygons with one vertex each pushed 5000 px out, and pushed
    // 10^7 px out in the same direction (what the Poincare projection yields
    // near the rim): the visible parts are nearly the same, and so should be
    // the times if clipping comes first.
    auto pushed = [&](double distance) {
        scene out = s;
        for (std::size_t i = 0; i < out.polygons.size(); ++i) {
            render::point& v = out.polygons[i][0];
            const double a = 0.37 * static_cast<double>(i);
            v = render::pt(v.x.to_double() + distance * std::cos(a), v.y.to_double() + distance * std::sin(a));
        }
        return out;
    };
    const scene near = pushed(5e3), far = pushed(1e7);
    const std::size_t bytes = static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4;
    std::vector<std::uint8_t> src(bytes, 1), dst(bytes, 2), out(bytes);
    references ref{};
    ref.cached = median_ms(runs, [&] {
        std::memcpy(dst.data(), src.data(), bytes);
        src[bytes / 2] ^= dst[bytes / 3];  // keep the copy observable
    });
    ref.streaming = streaming_copy_ms(bytes, ring_bytes, runs);
    std::printf("%dx%d: memcpy of a %zu-byte frame: cached %.3f ms (%.1f GB/s), memory %.3f ms (%.1f GB/s, %zu MiB rings)\n", w, h,
                bytes, ref.cached, bytes / ref.cached / 1e6, ref.streaming, bytes / ref.streaming / 1e6, ring_bytes >> 20);
    for (render::pixel_format f : {render::pixel_format::xrgb8888, render::pixel_format::rgb565}) {
        const std::size_t stride = static_cast<std::size_t>(w * render::bytes_per_pixel(f));
        const bool dither = f == render::pixel_format::rgb565;
        std::printf(" %s%s\n", render::format_name(f), dither ? " (dithered)" : "");
        row("clear + convert (one pass)", median_ms(runs, [&] {
                render::convert_and_clear(frame.view(), f, out.data(), stride, dither, 0x101828);
            }), ref);
        row("clear, then convert (two passes)", median_ms(runs, [&] {
                p.clear(0x101828);
                render::convert(frame.view(), f, out.data(), stride, dither);
            }), ref);
        row("convert only", median_ms(runs, [&] { render::convert(frame.view(), f, out.data(), stride, dither); }), ref);
        if (f != render::pixel_format::xrgb8888)
            continue;
        row("500 AA polygons", median_ms(runs, [&] { draw_polygons(p, s); }), ref);
        row("500 polygons, a vertex 5000 px out", median_ms(runs, [&] { draw_polygons(p, near); }), ref);
        row("500 polygons, a vertex 10^7 px out", median_ms(runs, [&] { draw_polygons(p, far); }), ref);
        row("2000 AA segments", median_ms(runs, [&] { draw_segments(p, s); }), ref);
        row("100 lines of text", median_ms(runs, [&] { draw_text_lines(p, s, h); }), ref);
        for (render::pixel_format g : {render::pixel_format::xrgb8888, render::pixel_format::rgb565}) {
            const std::string label = std::string("whole frame (draw, convert+clear ") + render::format_name(g) + ")";
            const std::size_t gs = static_cast<std::size_t>(w * render::bytes_per_pixel(g));
            row(label.c_str(), median_ms(runs, [&] {
                    // The canvas comes cleared from the previous frame's
                    // convert_and_clear (the warm-up run starts it so).
                    draw_polygons(p, s);
                    draw_segments(p, s);
                    draw_text_lines(p, s, h);
                    render::convert_and_clear(frame.view(), g, out.data(), gs, g == render::pixel_format::rgb565, 0x101828);
                }), ref);
        }
    }
}

// Only the whole 1280x720 frame, `frames` times, for instruction counts:
//   valgrind --tool=callgrind build/relhell-bench --frames 1   (and 3)
// the difference of the two totals, halved, is the count of one frame.
int whole_frames(int frames, render::pixel_format format)
{
    const int w = 1280, h = 720;
    render::canvas frame(w, h);
    render::painter p(frame.view());
    const scene s = make_scene(w, h);
    const std::size_t stride = static_cast<std::size_t>(w * render::bytes_per_pixel(format));
    std::vector<std::uint8_t> out(stride * h);
    std::uint32_t check = 0;
    p.clear(0x101828);
    for (int i = 0; i < frames; ++i) {
        draw_polygons(p, s);
        draw_segments(p, s);
        draw_text_lines(p, s, h);
        render::convert_and_clear(frame.view(), format, out.data(), stride, format == render::pixel_format::rgb565, 0x101828);
        for (std::size_t k = 0; k < out.size(); k += 61)
            check = check * 31 + out[k];
    }
    std::printf("%d frames, checksum %08x\n", frames, check);
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    if (argc == 3 && std::strcmp(argv[1], "--frames") == 0)
        return whole_frames(std::max(1, std::atoi(argv[2])), render::pixel_format::xrgb8888);
    if (argc > 1) {
        std::fprintf(stderr, "relhell-bench: unknown option %s (only --frames N)\n", argv[1]);
        return 2;
    }

    std::printf("renderer benchmark (process CPU time, medians of 21 runs; targets: clear+convert <= 2x memcpy,\n"
                "whole frame of 500 polygons + 2000 segments + 100 text lines <= 8x memcpy at 1280x720).\n"
                "Each time is divided by two references measured here: 'cached', a memcpy of one frame whose\n"
                "buffers stay in the CPU cache, and 'memory', a memcpy of frames streamed through %zu MiB rings,\n"
                "beyond the last-level cache, as a present to a framebuffer streams. A target met against\n"
                "'memory' only is met against the memory-speed reference, not against the cached copy.\n",
                ring_bytes >> 20);
    bench_size(1280, 720, 21);
    bench_size(1920, 1080, 21);
    return 0;
}
