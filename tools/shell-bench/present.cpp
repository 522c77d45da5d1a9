// make bench, shell part: the cost of presenting a frame through the real
// framebuffer sink (platform/fbdev.cpp, on a file in /dev/shm standing in for
// the screen memory, copy mode), with the clear of the next frame as a
// separate pass (draw clears, present converts) against the fused pass
// (present_and_clear: each row cleared right after it is converted).
#include "present.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "app/application.h"
#include "app/games.h"
#include "fbdev.h"
#include "host/files.h"
#include "render/painter.h"
#include "shell/game_settings.h"
#include "../bench/memcpy_reference.h"

namespace shell_bench {
namespace {

double thread_cpu_ms()
{
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

// A screen of w x h in `bpp` bits (xrgb8888 or rgb565), copy mode (no second
// page), in a file of /dev/shm so that the "screen" is ordinary memory.
std::unique_ptr<host::frame_sink> open_screen(int w, int h, int bpp, std::string& path)
{
    platform::fb_geometry g;
    g.id = "bench";
    g.xres = g.xres_virtual = w;
    g.yres = g.yres_virtual = h;
    g.bits_per_pixel = bpp;
    if (bpp == 32) g.red = {16, 8}, g.green = {8, 8}, g.blue = {0, 8};
    else g.red = {11, 5}, g.green = {5, 6}, g.blue = {0, 5};
    g.line_length = w * bpp / 8;
    g.smem_len = static_cast<std::size_t>(g.line_length) * h;
    char name[] = "/dev/shm/relhell-present-XXXXXX";
    int fd = mkstemp(name);
    if (fd < 0 || ftruncate(fd, static_cast<off_t>(g.smem_len)) != 0) return nullptr;
    path = name;
    platform::fb_options o;
    o.device = "bench";
    o.vsync = false;
    o.console = false;
    o.dither = bpp == 16;
    std::string error;
    auto sink = platform::open_fb_memory(fd, g, o, error);
    if (!sink) std::fprintf(stderr, "shell-bench: %s\n", error.c_str());
    return sink;
}

// Median over `runs` of the per-frame time of `frames` frames of `one`.
template <class Frame>
double median_ms(int runs, int frames, Frame one)
{
    std::vector<double> t;
    for (int r = 0; r < runs; ++r) {
        double start = thread_cpu_ms();
        for (int f = 0; f < frames; ++f) one();
        t.push_back((thread_cpu_ms() - start) / frames);
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

}  // namespace

void present_cost(int w, int h)
{
    double reference = bench::cached_memcpy_ms(static_cast<std::size_t>(w) * h * 4, thread_cpu_ms);
    std::printf("  reference: one cached memcpy of a %dx%d XRGB8888 frame %.3f ms\n", w, h, reference);
    shell::settings settings;
    shell::define_game_settings(settings);
    host::memory_files files;
    app::app_options ao;
    ao.data_dir = "/data";
    ao.games = app::built_in_game_ids();
    app::application a(settings, files, app::built_in_games(), ao);
    const std::uint32_t background = app::application::frame_background();
    for (int bpp : {32, 16}) {
        std::string path;
        std::unique_ptr<host::frame_sink> sink = open_screen(w, h, bpp, path);
        if (!sink) return;
        render::canvas canvas(w, h);
        render::painter p(canvas.view());
        // The present alone: the next frame's clear, then the conversion, against the fused pass.
        auto separate = [&] {
            p.clear(background);
            sink->present(canvas.view());
        };
        auto fused = [&] { sink->present_and_clear(canvas.view(), background); };
        // A whole title-screen frame: the application draws, the sink presents.
        auto title_separate = [&] {
            a.draw(p);
            sink->present(canvas.view());
        };
        auto title_fused = [&] {
            a.draw(p, true);
            sink->present_and_clear(canvas.view(), background);
        };
        const int runs = 15, frames = 20;
        double s = median_ms(runs, frames, separate), f = median_ms(runs, frames, fused);
        double ts = median_ms(runs, frames, title_separate), tf = median_ms(runs, frames, title_fused);
        const char* format = bpp == 32 ? "xrgb8888" : "rgb565 dithered";
        std::printf("  fb %s %dx%d: clear + present %.3f ms (%.2fx memcpy), present_and_clear %.3f ms (%.2fx): "
                    "%.2fx of before\n",
                    format, w, h, s, s / reference, f, f / reference, f / s);
        std::printf("  fb %s %dx%d, title screen drawn and presented: %.3f ms before, %.3f ms fused: %.2fx of before\n",
                    format, w, h, ts, tf, tf / ts);
        sink.reset();
        unlink(path.c_str());
    }
}

}  // namespace shell_bench
