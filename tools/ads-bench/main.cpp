// make bench, AdS part: whole frames of the default AdS game after 2 minutes of scripted play.
//
// A frame is what the shell does per displayed frame at 60 Hz: two simulation ticks (120 per
// second), the ship's view drawn into the canvas, and the copy out as XRGB8888 that clears the
// canvas to the frame background for the next frame (the present's one pass). Printed at
// 1280x720 and 800x480: the median and the 99th percentile of the process CPU time per frame,
// their ratio to a memcpy of one 32-bit frame measured in the same run, and the instructions
// per frame counted by callgrind (this program run again under valgrind, instrumenting only
// the measured frames).
#include <valgrind/callgrind.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "ads/game.h"
#include "render/canvas.h"
#include "render/convert.h"
#include "shell/game_settings.h"
#include "../bench/memcpy_reference.h"

namespace {

constexpr int ticks_per_frame = 2;
constexpr int play_ticks = 2 * 60 * 120;  // 2 minutes at 120 ticks per second
int burst_ticks = 30;

double cpu_ms() { return 1000.0 * static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// The scripted play: every 10 s a burst of thrust (a quarter of a second, about 0.12 of
// rapidity) in a direction that turns from burst to burst, and a missile every half second.
input::tick_command scripted(int t)
{
    input::tick_command c;
    if (t % 1200 < burst_ticks) {
        double a = 2.1 * (t / 1200);
        c.stick_x = static_cast<std::int16_t>(32767 * std::cos(a));
        c.stick_y = static_cast<std::int16_t>(32767 * std::sin(a));
    }
    if (t % 60 < 2) c.buttons |= input::bit(input::action::fire);
    return c;
}

struct bench_game {
    ads::game g;
    int tick = 0;

    bench_game()
    {
        shell::settings s;
        shell::define_game_settings(s);
        g.reset(s, 2024);
        for (; tick < play_ticks; ++tick) g.step(scripted(tick));
    }
    ads::view_stats frame(render::painter& p, render::canvas& c, std::vector<std::uint8_t>& out)
    {
        for (int k = 0; k < ticks_per_frame; ++k, ++tick) g.step(scripted(tick));
        ads::view_stats st = ads::draw_view(p, g.state(), g.view(), ads::ship_observer(g.state(), g.view()), {});
        // As the app's present: the copy out clears the canvas to the frame background the
        // next frame is drawn on (the view does not clear it again).
        render::convert_and_clear(c.view(), render::pixel_format::xrgb8888, out.data(),
                                  static_cast<std::size_t>(c.width()) * 4, false, shell::frame_background);
        return st;
    }
};

// Instructions per frame: the same run under callgrind, which counts only between the
// start and stop requests (the 2 minutes of play are run uninstrumented).
int callgrind_frames(int w, int h, int frames)
{
    bench_game b;
    render::canvas c(w, h);
    render::painter p(c.view());
    std::vector<std::uint8_t> out(static_cast<std::size_t>(w) * h * 4);
    b.frame(p, c, out);  // warm the painter's scratch
    CALLGRIND_START_INSTRUMENTATION;
    for (int i = 0; i < frames; ++i) b.frame(p, c, out);
    CALLGRIND_STOP_INSTRUMENTATION;
    return 0;
}

double counted_instructions(const char* self, int w, int h, int frames)
{
    std::string file = "build/ads-bench-" + std::to_string(w) + "x" + std::to_string(h) + ".callgrind";
    std::string cmd = "valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file=" + file + " " + self +
                      " --callgrind " + std::to_string(w) + " " + std::to_string(h) + " " + std::to_string(frames) +
                      " > /dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0) return -1;
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("totals:", 0) == 0) return std::atof(line.c_str() + line.find(':') + 1) / frames;
    return -1;
}

void bench_size(const char* self, int w, int h, int frames)
{
    bench_game b;
    render::canvas c(w, h);
    render::painter p(c.view());
    std::vector<std::uint8_t> out(static_cast<std::size_t>(w) * h * 4);
    ads::view_stats st = b.frame(p, c, out);
    std::vector<double> t;
    for (int i = 0; i < frames; ++i) {
        double start = cpu_ms();
        st = b.frame(p, c, out);
        t.push_back(cpu_ms() - start);
    }
    std::sort(t.begin(), t.end());
    double median = t[t.size() / 2], p99 = t[std::min(t.size() - 1, t.size() * 99 / 100)];
    double copy = bench::cached_memcpy_ms(static_cast<std::size_t>(w) * h * 4, cpu_ms);
    double ir = counted_instructions(self, w, h, 10);
    const ads::world& world = b.g.state();
    std::printf("%dx%d: %zu tiles and %zu objects drawn; %zu tiles and %zu objects in the world; hull %g%s\n", w, h,
                st.tiles, st.objects, world.tiles.size(), world.objects.size(), world.hp,
                world.game_over ? (", game over: " + world.reason).c_str() : "");
    std::printf("  memcpy of a 32-bit frame   %8.3f ms\n", copy);
    std::printf("  frame, median              %8.3f ms  %6.2fx memcpy\n", median, median / copy);
    std::printf("  frame, 99th percentile     %8.3f ms  %6.2fx memcpy\n", p99, p99 / copy);
    if (ir >= 0) std::printf("  instructions per frame     %8.2f M (callgrind)\n", ir / 1e6);
    else std::printf("  instructions per frame     (valgrind did not run)\n");
}

}  // namespace

int main(int argc, char** argv)
{
    if (argc == 5 && std::strcmp(argv[1], "--callgrind") == 0)
        return callgrind_frames(std::atoi(argv[2]), std::atoi(argv[3]), std::max(1, std::atoi(argv[4])));
    if (argc == 3 && std::strcmp(argv[1], "--burst") == 0) {  // how the script's ship fares
        burst_ticks = std::atoi(argv[2]);
        bench_game b;
        std::printf("burst %d: hull %g, tile distance %d, %s\n", burst_ticks, b.g.state().hp,
                    b.g.state().tiles.distance(b.g.state().ship.tile), b.g.state().reason.c_str());
        return 0;
    }
    if (argc > 1) {
        std::fprintf(stderr, "relhell-ads-bench: unknown option %s\n", argv[1]);
        return 2;
    }
    std::printf("AdS frame benchmark: 2 ticks + the ship's view + XRGB8888 copy-and-clear per frame, after 2 minutes of\n"
                "scripted play (process CPU time, 300 frames; targets at 1280x720: median <= 12x memcpy,\n"
                "<= 30 M instructions per frame)\n");
    bench_size(argv[0], 1280, 720, 300);
    bench_size(argv[0], 800, 480, 300);
    return 0;
}
