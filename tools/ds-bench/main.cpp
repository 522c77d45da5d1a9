// make bench, dS part: frames of a heavy wave scene (static starry fields, racks and
// machine-guns at once, at least 2,000 live bullets) drawn at 1280x720 and converted to
// XRGB8888: median and 99th-percentile frame time, the ratio to a memcpy of the frame measured
// in the same run, and callgrind's instruction count per frame (the program runs itself under
// valgrind when it is installed). Also the simulation's time per tick in that scene.
#include <time.h>
#include <valgrind/callgrind.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "ds/draw.h"
#include "ds/texture.h"
#include "ds/waves.h"
#include "shell/game.h"
#include "render/convert.h"
#include "../../platform/png.h"
#include "../bench/callgrind_count.h"
#include "../bench/memcpy_reference.h"

namespace {

constexpr int width = 1280, height = 720;

// This thread's CPU time: time stolen by other load on a shared machine does not count.
double cpu_ms()
{
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

const ds::pattern& named(std::string_view name)
{
    for (const ds::pattern& p : ds::default_patterns())
        if (name == p.name) return p;
    std::fprintf(stderr, "ds-bench: no wave named %.*s\n", static_cast<int>(name.size()), name.data());
    std::exit(2);
}

// The scene: static starry fields, racks and machine-guns one after another through the
// star time of the evaluation window around the ship (-5 tau .. 5 tau), pass after pass until at
// least 2,000 bullets are live, as in a game where these waves come densely. Most bullets are
// then far in star time from the ship, near its horizon, as in play; the ship cannot die (it
// only records its crashes).
struct scene {
    ds::params p;
    ds::world w;
};

std::size_t live_bullets(const ds::world& w)
{
    std::size_t live = 0;
    for (const ds::object& o : w.objects) live += o.kind == ds::object_kind::bullet && ds::in_window(o, w.ship.tb) ? 1 : 0;
    return live;
}

scene heavy_scene()
{
    scene s;
    s.p.waves = false;
    s.p.invincibility = 1e9;
    s.p.max_hp = 1e9;
    s.w = ds::new_world(s.p, 2024);
    s.w.objects.clear();
    s.w.pickup_cursor = 1e9;
    shell::rng r(2024, shell::gameplay_stream);
    const char* waves[] = {"static starry field", "rack", "machine-gun"};
    for (int pass = 0; live_bullets(s.w) < 2000; ++pass)
        for (double cursor = -5 * ds::tau + 0.37 * pass, k = 0; cursor < 5 * ds::tau; ++k)
            cursor = ds::emit(named(waves[static_cast<int>(k) % 3]), 0, cursor, 1, r, s.w.objects);
    return s;
}

// The game's default background: the built-in picture on the reference's schedule, 48 x 48
// flat-coloured quads at alpha 32 (view.ds_texture on); the scene's star time is inside its
// first window, where the picture covers the whole screen.
ds::texture default_background()
{
    ds::texture t;
    t.image = std::make_shared<const ds::texture_image>(ds::generated_image(2024));
    t.windows = ds::texture_schedule(static_cast<double>(t.image->width) / t.image->height, 2024, 100);
    return t;
}

// A per-pixel mapping of the same picture, measured to size it against the frame budget:
// every pixel's event on the present slice carried to the star's coordinates at the window's
// centre (M = L^s E), where the picture's point through it is the direction of (x0, x1, x2),
// its polar angle and longitude looked up in the picture. With block > 1 the (u, v) of the
// picture are computed exactly at the corners of block x block squares and interpolated inside.
void per_pixel_background(render::canvas& c, const ds::texture& t, const ds::world& w, int block)
{
    std::size_t index = 0;
    double fade = ds::texture_fade(t.windows, w.ship.tb, &index);
    auto alpha = static_cast<std::uint32_t>(std::lround(t.alpha * fade));
    math::mat4 m = math::ds_time(w.ship.tb - t.windows[index].centre) * w.ship.T;
    double cx = width / 2.0, cy = height / 2.0, r = 0.95 * std::fmin(width, height) / 2;
    auto uv = [&](double px, double py, double& u, double& v) {
        double a = (px - cx) / r, b = (cy - py) / r, q = 1 / (1 + a * a + b * b);
        math::vec4 x{{2 * a * q, 2 * b * q, (1 - a * a - b * b) * q, 0}};
        math::vec4 z = m * x;
        double n = std::sqrt(z[0] * z[0] + z[1] * z[1] + z[2] * z[2]);
        u = std::atan2(z[1], z[0]) / (2 * 3.141592653589793);
        v = std::acos(std::clamp(z[2] / n, -1.0, 1.0)) / 3.141592653589793;
    };
    const ds::texture_image& img = *t.image;
    std::uint32_t wgt = alpha + (alpha >> 7), keep = 256 - wgt;
    auto put = [&](std::uint32_t* px, double u, double v) {
        int tx = static_cast<int>((u - std::floor(u)) * img.width), ty = static_cast<int>(v * img.height);
        tx = std::min(tx, img.width - 1), ty = std::clamp(ty, 0, img.height - 1);
        std::uint32_t s = img.pixels[static_cast<std::size_t>(ty * img.width + tx)], d = *px;
        *px = (((s & 0xFF00FFu) * wgt + (d & 0xFF00FFu) * keep) >> 8 & 0xFF00FFu) |
              (((s & 0xFF00u) * wgt + (d & 0xFF00u) * keep) >> 8 & 0xFF00u);
    };
    render::image_view view = c.view();
    if (block <= 1) {
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                double u = 0, v = 0;
                uv(x + 0.5, y + 0.5, u, v);
                put(view.row(y) + x, u, v);
            }
        return;
    }
    for (int by = 0; by < height; by += block)
        for (int bx = 0; bx < width; bx += block) {
            double u[4], v[4];
            uv(bx, by, u[0], v[0]), uv(bx + block, by, u[1], v[1]);
            uv(bx, by + block, u[2], v[2]), uv(bx + block, by + block, u[3], v[3]);
            for (int k = 1; k < 4; ++k) u[k] -= std::round(u[k] - u[0]);  // across the seam
            for (int y = by; y < std::min(by + block, height); ++y) {
                double fy = (y + 0.5 - by) / block;
                double ul = u[0] + (u[2] - u[0]) * fy, ur = u[1] + (u[3] - u[1]) * fy;
                double vl = v[0] + (v[2] - v[0]) * fy, vr = v[1] + (v[3] - v[1]) * fy;
                double du = (ur - ul) / block, dv = (vr - vl) / block, uu = ul + du / 2, vv = vl + dv / 2;
                std::uint32_t* row = view.row(y);
                for (int x = bx; x < std::min(bx + block, width); ++x, uu += du, vv += dv) put(row + x, uu, vv);
            }
        }
}

// A frame as the game's loop makes it on a framebuffer or DRM screen: the view drawn over the
// frame background, which the last copy of the frame before (convert_and_clear) left in the
// canvas, and that copy; one painter for all frames, as the game keeps.
struct frame_target {
    render::canvas frame{width, height};
    std::vector<std::uint8_t> out = std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 4);
    render::painter p{frame.view()};

    frame_target() { p.clear(shell::frame_background); }
    void draw(const scene& s, const ds::texture* background = nullptr)
    {
        ds::view_options v;
        v.background = background;
        v.space = shell::frame_background, v.cleared = true;
        ds::draw_view(p, s.w, s.p, v, {s.w.ship, true});
        render::convert_and_clear(frame.view(), render::pixel_format::xrgb8888, out.data(),
                                  static_cast<std::size_t>(width) * 4, false, shell::frame_background);
    }
};

// `frames` frames, a tick of the simulation between them; under callgrind only the frames
// are counted (--collect-atstart=no, toggled here).
int counted_frames(int frames)
{
    scene s = heavy_scene();
    frame_target f;
    for (int i = 0; i < frames; ++i) {
        CALLGRIND_TOGGLE_COLLECT;
        f.draw(s);
        CALLGRIND_TOGGLE_COLLECT;
        ds::step(s.w, s.p, {});
    }
    std::printf("%d frames drawn\n", frames);
    if (const char* png = std::getenv("DS_BENCH_FRAME")) {  // the last frame, to look at the scene
        f.draw(s);  // the canvas is cleared behind the copy: the picture is the XRGB8888 copy
        render::canvas copy(width, height);
        render::unpack(f.out.data(), static_cast<std::size_t>(width) * 4, render::pixel_format::xrgb8888, copy.view());
        std::string error;
        if (!platform::write_png(png, copy.view(), error)) std::fprintf(stderr, "ds-bench: %s\n", error.c_str());
    }
    return 0;
}

// Runs this program under callgrind for `frames` frames; the instructions counted, or -1.
double instructions_per_frame(const char* self, int frames)
{
    double collected = bench::callgrind_instructions("--collect-atstart=no", self, "--count " + std::to_string(frames));
    return collected < 0 ? -1 : collected / frames;
}

}  // namespace

int main(int argc, char** argv)
{
    if (argc == 3 && std::strcmp(argv[1], "--count") == 0) return counted_frames(std::max(1, std::atoi(argv[2])));
    // --frames: the frame figures alone, quickly, to compare two builds run one after another.
    bool frames_only = argc == 2 && std::strcmp(argv[1], "--frames") == 0;
    if (argc > 1 && !frames_only) {
        std::fprintf(stderr, "ds-bench: unknown option %s (--count N or --frames)\n", argv[1]);
        return 2;
    }
    scene s = heavy_scene();
    std::size_t live = live_bullets(s.w);
    double copy = bench::cached_memcpy_ms(static_cast<std::size_t>(width) * height * 4, cpu_ms);
    frame_target f;
    f.draw(s);  // warm caches and scratch buffers
    std::vector<double> frame_ms, tick_ms;
    for (int i = 0; i < 240; ++i) {
        double t0 = cpu_ms();
        f.draw(s);
        double t1 = cpu_ms();
        ds::step(s.w, s.p, {});
        double t2 = cpu_ms();
        frame_ms.push_back(t1 - t0);
        tick_ms.push_back(t2 - t1);
    }
    std::sort(frame_ms.begin(), frame_ms.end());
    std::sort(tick_ms.begin(), tick_ms.end());
    double median = frame_ms[frame_ms.size() / 2], p99 = frame_ms[frame_ms.size() * 99 / 100];
    if (frames_only) {
        std::printf("memcpy %.3f ms  frame median %.3f ms %.2fx  p99 %.3f ms %.2fx\n", copy, median, median / copy, p99,
                    p99 / copy);
        return 0;
    }
    // The same frames with the game's default background, and the cost of a per-pixel mapping
    // of that picture alone (exact, and interpolated over 16 x 16 blocks).
    ds::texture background = default_background();
    auto median_of = [&](auto&& work, int frames) {
        std::vector<double> ms;
        for (int i = 0; i < frames; ++i) {
            double t0 = cpu_ms();
            work();
            ms.push_back(cpu_ms() - t0);
        }
        std::sort(ms.begin(), ms.end());
        return ms[ms.size() / 2];
    };
    double textured = median_of([&] { f.draw(s, &background); }, 120);
    double exact = median_of([&] { per_pixel_background(f.frame, background, s.w, 1); }, 9);
    double blocks = median_of([&] { per_pixel_background(f.frame, background, s.w, 16); }, 60);
    std::printf("dS benchmark: heavy wave scene (static fields, racks, machine-guns), %zu live bullets, 1280x720\n"
                "(thread CPU time, 240 frames; targets: median <= 12x memcpy, <= 30 M instructions per frame)\n",
                live);
    std::printf("  memcpy of a 1280x720 XRGB8888 frame   %8.3f ms\n", copy);
    std::printf("  frame (draw + convert), median         %8.3f ms  %6.2fx memcpy\n", median, median / copy);
    std::printf("  frame, 99th percentile                 %8.3f ms  %6.2fx memcpy\n", p99, p99 / copy);
    std::printf("  simulation tick, median                %8.3f ms\n", tick_ms[tick_ms.size() / 2]);
    std::printf("  frame with the background quads, median %7.3f ms  %6.2fx memcpy\n", textured, textured / copy);
    std::printf("  per-pixel background alone: exact      %8.3f ms  %6.2fx memcpy\n", exact, exact / copy);
    std::printf("  per-pixel background alone: 16px blocks %7.3f ms  %6.2fx memcpy\n", blocks, blocks / copy);
    double instructions = instructions_per_frame(argv[0], 10);
    if (instructions < 0) std::printf("  instructions per frame: valgrind not available\n");
    else std::printf("  instructions per frame (callgrind)     %8.2f M\n", instructions / 1e6);
    return 0;
}
