// main(): parses the command line, opens the frame sink and runs the game
// loop (for now the demonstration scene) on a Linux machine.
#include <cstdio>
#include <string>

#include "choose.h"
#include "demo/scene.h"
#include "host/clock.h"
#include "host/system.h"
#include "options.h"
#include "restore.h"
#include "version.h"

namespace {

constexpr std::int64_t tick_ns = 1'000'000'000 / 60;  // the fixed simulation step
constexpr long long headless_default_frames = 60;

struct loop_plan {
    bool lockstep;         // one tick per frame, no clock: reproducible frames
    bool sleep_between;    // pace frames with our own timer
    std::int64_t frame_ns;
    long long frames;      // -1: until quit
};

loop_plan plan_for(const platform::options& o, const platform::opened_output& out)
{
    bool headless = platform::is_headless(out.kind);
    int fps = o.fps > 0 ? o.fps : out.kind == platform::output_kind::term ? 30 : 60;
    long long frames = o.frames >= 0 ? o.frames : headless ? headless_default_frames : -1;
    return {headless || o.frames >= 0, !headless && !out.sink->paced(), 1'000'000'000 / fps, frames};
}

// Advances the scene to the time `now` in fixed ticks (at most 8 per frame,
// after which it gives up catching up rather than spiral).
void advance(demo::state& scene, std::int64_t& ticks_done, std::int64_t due, const input::tick_command& cmd)
{
    for (int n = 0; ticks_done < due && n < 8; ++n, ++ticks_done)
        demo::step(scene, cmd);
    ticks_done = due;
}

void run(const platform::options& o, platform::opened_output& out)
{
    loop_plan plan = plan_for(o, out);
    demo::state scene = demo::start(o.seed);
    render::canvas canvas;
    std::int64_t start = host::now_ns(), next_frame = start, ticks_done = 0;
    for (long long frame = 0; plan.frames < 0 || frame < plan.frames;) {
        std::int64_t now = host::now_ns();
        input::tick_command cmd = out.keyboard != nullptr ? out.keyboard->poll_keys(now) : input::tick_command{};
        if (cmd.held(input::action::quit))
            break;
        if (plan.lockstep)
            demo::step(scene, cmd);
        else
            advance(scene, ticks_done, (now - start) / tick_ns, cmd);

        if (out.sink->visible()) {
            host::video_mode mode = out.sink->mode();
            if (canvas.width() != mode.width || canvas.height() != mode.height)
                canvas = render::canvas(mode.width, mode.height);
            demo::draw(scene, canvas.view());
            if (o.print_hashes)
                std::printf("frame %lld hash %08x\n", frame, demo::frame_hash(canvas.view()));
            out.sink->present(canvas.view());
            ++frame;
        } else {
            next_frame = now + 50'000'000;  // switched away: idle, poll the switch back
        }
        if (plan.sleep_between || !out.sink->visible()) {
            next_frame = std::max(next_frame + plan.frame_ns, now);
            host::sleep_until_ns(next_frame);
        }
    }
}

}  // namespace

int main(int argc, char** argv)
{
    platform::options o;
    std::string error;
    if (!platform::parse_options(argc, argv, o, error)) {
        std::fprintf(stderr, "relhell: %s (see --help)\n", error.c_str());
        return 2;
    }
    if (o.help) {
        std::fputs(platform::usage_text(), stdout);
        return 0;
    }
    if (o.version) {
        std::printf("%s %s\n", rh::program_name, rh::version);
        return 0;
    }
    platform::install_exit_handlers();
    platform::opened_output out;
    if (!platform::open_output(o, out, error))
        host::fatal(error.c_str(), 2);
    std::string banner = out.sink->banner();
    bool on_screen = out.kind == platform::output_kind::term;
    if (!on_screen)
        std::fprintf(stderr, "relhell: %s\n", banner.c_str());
    run(o, out);
    out.sink.reset();
    if (on_screen)
        std::fprintf(stderr, "relhell: %s\n", banner.c_str());
    return 0;
}
