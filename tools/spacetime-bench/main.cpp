// make bench, spacetime part: the spacetime views of both games at 1280x720 in busy scenes:
// AdS after 5 s of scripted play with ads.rock_density=1 (many bodies and wall tiles near), dS
// after 10 s (hundreds of wave objects).
//
// For each view: the median and 99th percentile of the process CPU time of drawing one frame
// (the simulation stepping two ticks between frames, not timed), against the 16.7 ms of a
// 60 Hz frame, and the instructions per frame counted by callgrind (this program run again
// under valgrind for a few frames of that view, instrumenting only the drawing).
#include <valgrind/callgrind.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include "ads/game.h"
#include "ads/spacetime_view.h"
#include "ds/dual_view.h"
#include "ds/game.h"
#include "render/canvas.h"
#include "shell/game_settings.h"
#include "../bench/callgrind_count.h"

namespace {

constexpr int width = 1280, height = 720;
constexpr int ads_ticks = 5 * 120, ds_ticks = 10 * 120;

double cpu_ms() { return 1000.0 * static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

input::tick_command scripted(int t)
{
    input::tick_command c;
    if (t % 1200 < 30) {
        double a = 2.1 * (t / 1200);
        c.stick_x = static_cast<std::int16_t>(32767 * std::cos(a));
        c.stick_y = static_cast<std::int16_t>(32767 * std::sin(a));
    }
    if (t % 60 < 2) c.buttons |= input::bit(input::action::fire);
    return c;
}

shell::settings defaults()
{
    shell::settings s;
    shell::define_game_settings(s);
    return s;
}

// One view of one game: steps its game and draws the view into `p`.
struct view_case {
    const char* name;
    std::function<void()> step;
    std::function<void(render::painter&)> draw;
};

struct games {
    ads::game a;
    ds::game d;
    int ta = 0, td = 0;
    games()
    {
        shell::settings s = defaults();
        d.reset(s, 2024);
        if (std::string e = s.set("ads.rock_density", "1"); !e.empty()) std::fprintf(stderr, "spacetime-bench: %s\n", e.c_str());
        a.reset(s, 2024);
        for (; ta < ads_ticks; ++ta) a.step(scripted(ta));
        for (; td < ds_ticks && !d.over(); ++td) d.step(scripted(td));
    }
};

std::vector<view_case> cases(games& g)
{
    auto step_a = [&g] {
        for (int i = 0; i < 2; ++i) g.a.step(scripted(g.ta++));
    };
    auto step_d = [&g] {
        for (int i = 0; i < 2 && !g.d.over(); ++i) g.d.step(scripted(g.td++));
    };
    spacetime::options eye, outside;
    outside.camera = spacetime::eye::outside;
    return {
        {"AdS spacetime, ship's eye", step_a, [&g, eye](render::painter& p) { ads::draw_spacetime(p, g.a.state(), eye, false); }},
        {"AdS spacetime, outside", step_a, [&g, outside](render::painter& p) { ads::draw_spacetime(p, g.a.state(), outside, false); }},
        {"AdS dual spacetime", step_a, [&g, eye](render::painter& p) { ads::draw_spacetime(p, g.a.state(), eye, true); }},
        {"dS spacetime, ship's eye", step_d,
         [&g, eye](render::painter& p) { ds::draw_spacetime(p, g.d.state(), g.d.parameters(), eye, g.d.state().ship); }},
        {"dS spacetime, outside", step_d,
         [&g, outside](render::painter& p) { ds::draw_spacetime(p, g.d.state(), g.d.parameters(), outside, g.d.state().ship); }},
        {"dS H^3 dual, perspective", step_d,
         [&g](render::painter& p) { ds::draw_dual(p, g.d.state(), g.d.parameters(), {false}, g.d.state().ship); }},
        {"dS H^3 dual, Klein ball", step_d,
         [&g](render::painter& p) { ds::draw_dual(p, g.d.state(), g.d.parameters(), {true}, g.d.state().ship); }},
    };
}

int counted(std::size_t which, int frames)
{
    games g;
    std::vector<view_case> all = cases(g);
    if (which >= all.size()) return 2;
    render::canvas c(width, height);
    render::painter p(c.view());
    all[which].draw(p);
    for (int i = 0; i < frames; ++i) {
        all[which].step();
        CALLGRIND_START_INSTRUMENTATION;
        all[which].draw(p);
        CALLGRIND_STOP_INSTRUMENTATION;
    }
    return 0;
}

double instructions_per_frame(const char* self, std::size_t which, int frames)
{
    double collected = bench::callgrind_instructions("--instr-atstart=no", self,
                                                     "--count " + std::to_string(which) + " " + std::to_string(frames));
    return collected < 0 ? -1 : collected / frames;
}

double percentile(std::vector<double> v, double q)
{
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

}  // namespace

int main(int argc, char** argv)
{
    if (argc == 4 && std::strcmp(argv[1], "--count") == 0)
        return counted(static_cast<std::size_t>(std::atoi(argv[2])), std::max(1, std::atoi(argv[3])));
    bool no_callgrind = argc == 2 && std::strcmp(argv[1], "--no-callgrind") == 0;
    if (argc > 1 && !no_callgrind) {
        std::fprintf(stderr, "spacetime-bench: unknown option %s (--no-callgrind, or --count VIEW N)\n", argv[1]);
        return 2;
    }
    games g;
    std::vector<view_case> all = cases(g);
    render::canvas c(width, height);
    render::painter p(c.view());
    std::printf("spacetime views at %dx%d (CPU time per frame, 120 frames; target: p99 <= 16.7 ms)\n", width, height);
    std::printf("  AdS: %zu bodies and %zu wall tiles near; dS: %zu objects\n", g.a.state().bodies_near.size(),
                g.a.state().walls_near.size(), g.d.state().objects.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
        all[i].draw(p);
        std::vector<double> ms;
        for (int f = 0; f < 120; ++f) {
            all[i].step();
            double t0 = cpu_ms();
            all[i].draw(p);
            ms.push_back(cpu_ms() - t0);
        }
        double instructions = no_callgrind ? -1 : instructions_per_frame(argv[0], i, 5);
        std::printf("  %-28s median %6.2f ms  p99 %6.2f ms", all[i].name, percentile(ms, 0.5), percentile(ms, 0.99));
        if (instructions >= 0) std::printf("  %7.2f M instructions", instructions / 1e6);
        std::printf("\n");
    }
    return 0;
}
