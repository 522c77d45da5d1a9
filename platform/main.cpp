// main(): the command line of build/relhell, then one of: the game (the
// application on the chosen screen, input polled once per tick), a
// headless run or replay check, the device listing, or the demonstration
// scene of the renderer.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "app/application.h"
#include "app/frame.h"
#include "app/games.h"
#include "choose.h"
#include "ds_texture.h"
#include "gif_export.h"
#include "demo/scene.h"
#include "headless.h"
#include "huge_buffers.h"
#include "host/clock.h"
#include "host/system.h"
#include "input.h"
#include "live_trace.h"
#include "options.h"
#include "restore.h"
#include "shell/config.h"
#include "shell/game_settings.h"
#include "shell/loop.h"
#include "shell/startup.h"
#include "version.h"

namespace {

constexpr long long headless_default_frames = 60;

// Options of the whole program that neither the shell's nor the sinks'
// parser knows: what to run, and the spellings of the headless interface.
struct program_options {
    bool demo = false;
    bool list_inputs = false;
    bool dump_given = false;
    std::string dump_dir = "relhell-frames";
    int dump_every = 1;
    std::string format = "png";  // png, or a raw pixel format
    std::string export_dir;      // --export DIR: a replay as numbered PNG frames
    std::string export_gif;      // --export FILE.gif: a replay as an animated GIF
};

const char* program_usage()
{
    return "usage: relhell [options]\n"
           "the game:\n"
           "  --game ads|ds       Play starts this game (no game choice); the game of --headless\n"
           "  --seed N            seed of the first game (then N+1, ...), 0..2^64-1\n"
           "  --kiosk             cabinet mode: attract mode, never exits on its own\n"
           "  --replay FILE       watch a replay, checking its hashes (P pause, Q/E step or speed,\n"
           "                      Space reverse, Tab observer, arrows fly the free camera)\n"
           "  --replay FILE --export DIR [--export-every K]\n"
           "                      write the replay as DIR/frame-NNNNNN.png, one frame every K ticks\n"
           "                      (default 1; picture size --size WxH), checking its hashes\n"
           "  --replay FILE --export FILE.gif [--export-every K]\n"
           "                      the same frames as one animated GIF, at the replay's pace\n"
           "  --record FILE       write every game's replay to FILE\n"
           "  --set KEY=VALUE     override a setting (repeatable)\n"
           "  --config FILE       read FILE instead of ~/.config/relhell/relhell.conf\n"
           "  --data-dir DIR      high scores and last replays here\n"
           "  --list-inputs       list the input devices and their mappings\n"
           "  --demo              the renderer's demonstration scene instead of the game\n"
           "headless (no device): relhell --headless --game ads|ds --ticks N [--seed N]\n"
           "  [--input FILE] [--trace FILE] [--record FILE] [--dump DIR --dump-every K]\n"
           "  [--size WxH] [--format png|xrgb8888|xbgr8888|rgb565|bgr565], or --headless --replay FILE\n";
}

// Splits the shell parser's leftovers into ours and the sinks' (argv form).
bool take_program_options(const std::vector<std::string>& rest, program_options& p, std::vector<std::string>& sink_args,
                          std::string& error)
{
    sink_args = {"relhell"};
    for (std::size_t i = 0; i < rest.size(); ++i) {
        std::string arg = rest[i], value;
        bool has_value = false;
        if (auto eq = arg.find('='); arg.starts_with("--") && eq != std::string::npos)
            value = arg.substr(eq + 1), arg = arg.substr(0, eq), has_value = true;
        bool valued = arg == "--dump" || arg == "--format" || arg == "--export" || arg == "--export-every";
        if (valued && !has_value) {
            if (i + 1 >= rest.size()) return error = "option " + arg + " needs a value", false;
            value = rest[++i];
        }
        if (arg == "--export") {
            if (value.empty()) return error = "option --export: bad value ''", false;
            if (value.size() > 4 && value.ends_with(".gif")) p.export_gif = value;
            else p.export_dir = value, p.dump_dir = value, p.dump_given = true;
        } else if (arg == "--export-every") {
            if (value.empty() || value.size() > 9 || value.find_first_not_of("0123456789") != std::string::npos ||
                std::stoi(value) < 1)
                return error = "option --export-every: bad value '" + value + "'", false;
            sink_args.push_back("--dump-every=" + value);
        } else if (arg == "--demo" && !has_value) p.demo = true;
        else if (arg == "--list-inputs" && !has_value) p.list_inputs = true;
        else if (arg == "--dump" || arg == "--dump-dir") {
            if (value.empty() && arg == "--dump") return error = "option --dump: bad value ''", false;
            sink_args.push_back("--dump-dir");
            if (arg == "--dump") sink_args.push_back(value), p.dump_dir = value, p.dump_given = true;
            else if (has_value) sink_args.back() += "=" + value, p.dump_dir = value, p.dump_given = true;
        } else if (arg == "--format") {
            render::pixel_format f;
            if (value != "png" && !render::parse_format(value.c_str(), f))
                return error = "option --format: bad value '" + value + "'", false;
            p.format = value;
            sink_args.push_back("--output=" + std::string(value == "png" ? "png" : "raw"));
            if (value != "png") sink_args.push_back("--raw-format=" + value);
        } else {
            sink_args.push_back(rest[i]);
        }
    }
    return true;
}

shell::environment environment_from_os()
{
    auto get = [](const char* name) { const char* v = std::getenv(name); return std::string(v ? v : ""); };
    return {get("HOME"), get("XDG_CONFIG_HOME"), get("XDG_DATA_HOME")};
}

input::tick_input poll_input(platform::opened_output& out, std::int64_t now);

// The renderer's demonstration scene, one tick per frame on the headless
// sinks (reproducible frames) and at 60 ticks per second on screens.
void run_demo(const platform::options& o, platform::opened_output& out)
{
    bool headless = platform::is_headless(out.kind);
    long long frames = o.frames >= 0 ? o.frames : headless ? headless_default_frames : -1;
    demo::state scene = demo::start(o.seed);
    render::canvas canvas;
    std::int64_t next = host::now_ns();
    for (long long frame = 0; frames < 0 || frame < frames; ++frame) {
        input::tick_command cmd = headless ? input::tick_command{} : poll_input(out, host::now_ns()).player[0];
        if (cmd.held(input::action::quit)) break;
        demo::step(scene, cmd);
        host::video_mode mode = out.sink->mode();
        if (canvas.width() != mode.width || canvas.height() != mode.height) canvas = render::canvas(mode.width, mode.height);
        demo::draw(scene, canvas.view());
        if (o.print_hashes) std::printf("frame %lld hash %08x\n", frame, demo::frame_hash(canvas.view()));
        if (out.sink->visible()) out.sink->present(canvas.view());
        if (!headless) host::sleep_until_ns(next += 1'000'000'000 / 60);
    }
}

void print_messages(app::application& a)
{
    for (const std::string& m : a.take_messages()) std::fprintf(stderr, "relhell: %s\n", m.c_str());
}

// One tick of input: the terminal's bytes go through the input layer's
// decoder with every other device's, so there is one key path.
input::tick_input poll_input(platform::opened_output& out, std::int64_t now)
{
    if (out.keyboard) {
        std::uint8_t bytes[512];
        while (std::size_t n = out.keyboard->read_keyboard(bytes, sizeof bytes))
            platform::input_terminal_bytes(bytes, n, now);
    }
    return platform::input_poll(now);
}

// The game: the application at the settings' tick rate, drawn at the
// sink's rate; on the headless sinks one tick per frame.
// trace: --trace outside headless runs (platform/live_trace.h), or null.
int run_game(const platform::options& o, platform::opened_output& out, app::application& a, int tick_rate,
             std::FILE* trace)
{
    render::canvas canvas;
    // One painter for the whole run: its scratch memory (the rasterizer's
    // buffers, the capsules' direction tables) is made once, not every frame.
    render::painter p(canvas.view());
    bool cleared = false;  // the canvas holds the frame background (cleared behind the last present)
    auto draw = [&] {
        if (!out.sink->visible()) return;
        host::video_mode mode = out.sink->mode();
        if (canvas.width() != mode.width || canvas.height() != mode.height)
            canvas = render::canvas(mode.width, mode.height), cleared = false;
        p.set_target(canvas.view());
        a.draw(p, cleared);
        out.sink->present_and_clear(canvas.view(), app::application::frame_background());
        cleared = true;
    };
    if (platform::is_headless(out.kind)) {
        long long frames = o.frames >= 0 ? o.frames : headless_default_frames;
        for (long long f = 0; f < frames && !a.quit(); ++f) {
            a.tick({});
            draw();
            print_messages(a);
        }
        return a.diverged() ? 1 : 0;
    }
    int fps = o.fps > 0 ? o.fps : out.kind == platform::output_kind::term ? 30 : 60;
    shell::loop_config config{tick_rate, 12, out.sink->paced() ? 0 : fps};
    shell::frame_loop loop(config, host::system_clock());
    std::int64_t ticks = 0;
    while (!a.quit() && (o.frames < 0 || loop.frames_drawn() < o.frames)) {
        loop.run_frame(
            [&](std::int64_t) {
                input::tick_input in = poll_input(out, host::now_ns());
                a.tick(in.player[0], in.hold ? std::string_view(in.notice) : std::string_view());
                if (trace) {
                    std::string line = platform::live_trace_line(++ticks, in.player[0], in.hold, a);
                    std::fwrite(line.data(), 1, line.size(), trace);
                    std::fflush(trace);
                }
            },
            draw);
        print_messages(a);
    }
    return a.diverged() ? 1 : 0;
}

// --export FILE.gif: frames `--export-every` ticks apart at the replay's own tick rate. An error
// while writing is kept (later frames are skipped) and reported once at the end.
class gif_export {
public:
    std::string start(const std::string& path, const std::string& replay_file, const platform::options& o)
    {
        host::read_result file = host::system_files().read(replay_file);
        shell::decoded_replay r = shell::decode_replay(file.data, replay_file);
        int rate = r.value ? static_cast<int>(r.value->header.tick_rate) : 120;
        clock_.emplace(o.dump_every, rate);
        std::string error;
        return writer_.open(path, o.width, o.height, error) ? std::string() : error;
    }
    void add(const render::image_view& frame)
    {
        if (error_.empty()) writer_.add(frame, clock_->next_delay(), error_);
    }
    std::string finish()
    {
        if (error_.empty()) writer_.finish(error_);
        return error_;
    }
    long long frames() const { return writer_.frames(); }

private:
    platform::gif_writer writer_;
    std::optional<platform::gif_clock> clock_;
    std::string error_;
};

// --headless: the shell's run, with frames dumped every K ticks when --dump is given.
int run_headless(const shell::shell_options& so, const program_options& p, const platform::options& o,
                 const shell::settings& s)
{
    std::vector<std::string> built = app::built_in_game_ids();
    if (so.replay_file.empty() && std::find(built.begin(), built.end(), so.game) == built.end()) {
        std::fprintf(stderr, "relhell: --game %s: this program is built without that game\n", so.game.c_str());
        return shell::exit_bad_input;
    }
    shell::game* current = nullptr;
    shell::game_factory games = app::built_in_games();
    if (std::string e; !platform::with_ds_texture(games, s, e)) {
        std::fprintf(stderr, "relhell: %s\n", e.c_str());
        return shell::exit_bad_input;
    }
    shell::game_factory watched = [&](std::string_view id) {
        std::unique_ptr<shell::game> g = games(id);
        current = g.get();
        return g;
    };
    std::FILE* trace = nullptr;
    if (!so.trace_file.empty() && !(trace = std::fopen(so.trace_file.c_str(), "w"))) {
        std::fprintf(stderr, "relhell: %s: cannot write\n", so.trace_file.c_str());
        return shell::exit_bad_input;
    }
    std::unique_ptr<host::frame_sink> sink;
    bool drawn = p.dump_given || !p.export_gif.empty();
    render::canvas canvas(drawn ? o.width : 1, drawn ? o.height : 1);
    if (p.dump_given) {
        platform::dump_options d;
        d.dir = p.dump_dir, d.width = o.width, d.height = o.height, d.png = p.format == "png";
        d.raw_format = o.raw_format, d.rotate = o.rotate, d.dither = o.dither;
        std::string error;
        if (!(sink = platform::open_dump(d, error))) host::fatal(error.c_str(), 2);
    }
    shell::headless_io io;
    if (trace) io.trace = [&](std::string_view line) { std::fwrite(line.data(), 1, line.size(), trace); };
    io.log = [](std::string_view m) { std::fprintf(stderr, "relhell: %.*s\n", static_cast<int>(m.size()), m.data()); };
    long long frames = 0;
    render::painter painter(canvas.view());  // kept for the run, as in run_game
    gif_export gif;
    if (!p.export_gif.empty()) {
        if (std::string e = gif.start(p.export_gif, so.replay_file, o); !e.empty()) {
            std::fprintf(stderr, "relhell: %s\n", e.c_str());
            return shell::exit_bad_input;
        }
        io.after_tick = [&](std::int64_t ticks) {
            if (!current || ticks % o.dump_every != 0) return;
            app::draw_game_frame(painter, *current);
            gif.add(canvas.view());
        };
    }
    if (sink) io.after_tick = [&](std::int64_t ticks) {
        if (!current || ticks % o.dump_every != 0) return;
        app::draw_game_frame(painter, *current);
        sink->present(canvas.view());
        ++frames;
    };
    int status = shell::run_headless_command(so, s, host::system_files(), watched, io);
    if (!p.export_gif.empty() && gif.frames() == 0)
        std::fprintf(stderr, "relhell: %s: no frames, nothing written\n", p.export_gif.c_str());
    else if (!p.export_gif.empty()) {
        std::string e = gif.finish();
        if (!e.empty()) return std::fprintf(stderr, "relhell: %s\n", e.c_str()), shell::exit_bad_input;
        std::fprintf(stderr, "relhell: %s: %lld frames of %dx%d, one every %d ticks\n", p.export_gif.c_str(),
                     gif.frames(), o.width, o.height, o.dump_every);
    }
    if (!p.export_dir.empty())
        std::fprintf(stderr, "relhell: %s: %lld frames of %dx%d, one every %d ticks\n", p.export_dir.c_str(), frames,
                     o.width, o.height, o.dump_every);
    if (trace) std::fclose(trace);
    return status;
}

int fail(const std::string& message)
{
    std::fprintf(stderr, "relhell: %s (see --help)\n", message.c_str());
    return 2;
}

}  // namespace

int main(int argc, char** argv)
{
    platform::use_huge_page_buffers();
    shell::shell_options so;
    program_options p;
    std::vector<std::string> sink_args;
    std::string error = shell::parse_shell_options(argc, argv, so);
    if (!error.empty()) return fail(error);
    if (!take_program_options(so.rest, p, sink_args, error)) return fail(error);
    std::vector<const char*> sink_argv;
    for (const std::string& a : sink_args) sink_argv.push_back(a.c_str());
    platform::options o;
    if (!platform::parse_options(static_cast<int>(sink_argv.size()), sink_argv.data(), o, error)) return fail(error);
    o.seed = static_cast<std::uint32_t>(so.seed);
    o.dump_every = std::max(1, o.dump_every);
    if (o.help) return std::fputs(program_usage(), stdout), std::fputs(platform::usage_text(), stdout), 0;
    if (o.version) return std::printf("%s %s\n", rh::program_name, rh::version), 0;
    platform::input_options inputs;
    inputs.config_file = so.config_file;  // the input mapping reads the same file as the settings
    if (p.list_inputs) return platform::list_inputs(stdout, inputs);

    shell::settings settings;
    shell::define_game_settings(settings);
    shell::environment env = environment_from_os();
    for (const std::string& d : shell::configure(host::system_files(), env, so, settings))
        std::fprintf(stderr, "relhell: %s\n", d.c_str());
    if (!o.rotate_given) platform::parse_rotation(settings.choice("display.rotate"), o.rotate);
    if (!p.export_dir.empty() && (so.replay_file.empty() || p.format != "png"))
        return fail("--export needs --replay FILE (and writes PNG frames)");
    if (!p.export_gif.empty() && (so.replay_file.empty() || p.dump_given))
        return fail("--export FILE.gif needs --replay FILE (and no --dump)");
    if (so.headless || !p.export_dir.empty() || !p.export_gif.empty()) {
        platform::input_check(inputs, stderr);
        return run_headless(so, p, o, settings);
    }

    std::optional<shell::replay> replay;
    if (!so.replay_file.empty()) {
        host::read_result file = host::system_files().read(so.replay_file);
        if (file.status != host::read_status::ok) return std::fprintf(stderr, "relhell: %s\n", file.error.c_str()), 2;
        shell::decoded_replay d = shell::decode_replay(file.data, so.replay_file);
        if (!d.value) return std::fprintf(stderr, "relhell: %s\n", d.error.c_str()), 2;
        replay = std::move(d.value);
    }

    std::FILE* trace = nullptr;
    if (!so.trace_file.empty() && !(trace = std::fopen(so.trace_file.c_str(), "w")))
        return std::fprintf(stderr, "relhell: %s: cannot write\n", so.trace_file.c_str()), 2;
    platform::install_exit_handlers();
    platform::opened_output out;
    if (!platform::open_output(o, out, error)) host::fatal(error.c_str(), 2);
    std::string banner = out.sink->banner();
    bool on_screen = out.kind == platform::output_kind::term;
    if (!on_screen) std::fprintf(stderr, "relhell: %s\n", banner.c_str());
    int status = 0;
    // The null and dump sinks run in lockstep without input: such a run opens
    // no input device (no evdev, hotplug watch, hidraw, USB or GPIO).
    bool devices = !platform::is_headless(out.kind);
    if (devices) platform::input_open(inputs, stderr);
    else platform::input_check(inputs, stderr);
    if (p.demo) {
        run_demo(o, out);
    } else {
        app::app_options ao;
        ao.kiosk = so.kiosk;
        ao.seed = so.seed;
        ao.data_dir = shell::data_dir(env, so.data_dir);
        ao.config_file = so.config_file.empty() ? shell::user_config_file(env) : so.config_file;
        ao.record_file = so.record_file;
        ao.games = app::built_in_game_ids();
        ao.only_game = so.game;
        shell::game_factory games = app::built_in_games();
        if (std::string e; !platform::with_ds_texture(games, settings, e)) {
            out.sink.reset();
            if (devices) platform::input_close();
            return std::fprintf(stderr, "relhell: %s\n", e.c_str()), 2;
        }
        app::application a(settings, host::system_files(), std::move(games), ao);
        print_messages(a);
        if (replay) {
            if (std::string e = a.watch(*replay, so.replay_file); !e.empty()) {
                out.sink.reset();
                if (devices) platform::input_close();
                return std::fprintf(stderr, "relhell: %s\n", e.c_str()), 2;
            }
        }
        status = run_game(o, out, a, static_cast<int>(settings.integer("game.tick_rate")), trace);
        print_messages(a);
    }
    if (devices) platform::input_close();
    out.sink.reset();
    if (trace) std::fclose(trace);
    if (on_screen) std::fprintf(stderr, "relhell: %s\n", banner.c_str());
    return status;
}
