// make bench, shell part: what an hour of play costs (time per tick in the
// last simulated minute against the first, replay bytes per minute), the
// start-up of build/relhell to its first presented frame (against the cost
// of starting /bin/true, measured here), and the peak memory of a 10-minute
// game drawn at 1280x720 (against the same child run for no tick at all).
//
//   relhell-shell-bench [--relhell PATH] [--minutes N] [--runs N] [--startup-only | --present-only]
//   relhell-shell-bench --child GAME TICKS WxH DRAW_EVERY slow|default   (the measured child)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "present.h"
#include "app/frame.h"
#include "app/games.h"
#include "ds/game.h"
#include "ds/pilot.h"
#include "render/painter.h"
#include "shell/game_settings.h"
#include "shell/input_script.h"
#include "shell/replay.h"
#include "shell/run.h"
#include "shell/settings.h"

extern char** environ;

namespace {

constexpr int tick_rate = 120;
constexpr std::int64_t minute = 60 * tick_rate;

std::int64_t thread_cpu_ns()
{
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return std::int64_t(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

std::int64_t wall_ns()
{
    timespec t{};
    clock_gettime(CLOCK_MONOTONIC, &t);
    return std::int64_t(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

// Settings that let one game last the measured time: the resource maxima
// and the hull at the top of their ranges. `slow` also runs the ship's
// clock at a quarter of the default pace, so that an hour fits in 100 tau of
// oxygen (the ranges do not allow more).
shell::settings endurance_settings(const std::string& game, bool slow)
{
    shell::settings s;
    shell::define_game_settings(s);
    const char* sets[][2] = {{"max_oxygen", "100tau"}, {"max_fuel", "100tau"},   {"max_hp", "100"},
                             {"max_ammo", "1000"},     {"invincibility", "tau"}};
    for (auto& [key, value] : sets) s.set(game + "." + key, value);
    if (game == "ds") s.set("ds.lost_after", "100");
    if (slow) s.set(game + ".simspeed", game == "ads" ? "tau/40" : "tau/80");
    return s;
}

// A player who keeps moving and shooting: every 2.5 s a 1/3 s burst of
// thrust, turning through up, left, down and right (so the ship neither
// runs away nor stands still), and a missile every other burst.
shell::input_script player_script(std::int64_t ticks)
{
    const char* directions[] = {"thrust_up", "thrust_left", "thrust_down", "thrust_right"};
    std::string text;
    for (std::int64_t t = 0, n = 0; t < ticks; t += 300, ++n) {
        std::string d = directions[n % 4], fire = n % 2 == 0 ? " fire=" : "";
        text += std::to_string(t) + " " + d + "=1" + (fire.empty() ? "" : fire + "1") + "\n";
        text += std::to_string(t + 40) + " " + d + "=0" + (fire.empty() ? "" : fire + "0") + "\n";
    }
    shell::input_script script;
    std::vector<std::string> errors = shell::parse_input_script(text, "bench-script", script);
    if (!errors.empty()) std::fprintf(stderr, "shell-bench: %s\n", errors.front().c_str()), std::exit(1);
    return script;
}

// One game, recorded as the application records it, for `minutes`
// simulated minutes; prints the CPU time per tick of the first minute and
// of the last whole minute played (before the game ended, if it did) and
// the replay's size. The dS ship flies ds::keep_the_star (the home star kept
// close, a missile every 90 ticks): on the bursts of the script it loses the
// star and the game ends within the hour.
void history(const std::string& id, int minutes)
{
    shell::settings s = endurance_settings(id, true);
    std::unique_ptr<shell::game> g = app::built_in_games()(id);
    std::int64_t ticks = minutes * minute;
    shell::input_script script = player_script(ticks);
    g->reset(s, 1);
    shell::replay_recorder recorder(shell::make_replay_header(s, id, 1));
    recorder.start(g->state_hash());
    std::vector<std::int64_t> per_minute(static_cast<std::size_t>(minutes), 0);
    std::vector<std::int64_t> objects(static_cast<std::size_t>(minutes), 0);
    std::int64_t over_at = -1, start = wall_ns();
    shell::trace_record r;
    const auto* ds_game = dynamic_cast<const ds::game*>(g.get());
    for (std::int64_t t = 0; t < ticks; ++t) {
        input::tick_command c = ds_game ? ds::keep_the_star(ds_game->state(), t) : script.at(t);
        std::int64_t t0 = thread_cpu_ns();
        g->step(c);
        recorder.record(c);
        if (recorder.hash_due()) recorder.record_hash(g->state_hash());
        per_minute[static_cast<std::size_t>(t / minute)] += thread_cpu_ns() - t0;
        if (over_at < 0 && g->over()) over_at = t + 1;
        if ((t + 1) % minute == 0) {
            g->trace(r);
            objects[static_cast<std::size_t>(t / minute)] = r.objects;
        }
    }
    std::size_t last = static_cast<std::size_t>(over_at < 0 ? minutes - 1 : std::max<std::int64_t>(0, over_at / minute - 1));
    std::size_t bytes = shell::encode_replay(recorder.recorded()).size();
    double first_us = per_minute[0] / 1e3 / minute, last_us = per_minute[last] / 1e3 / minute;
    std::printf("  %-3s %d simulated minutes in %.1f s: minute 1 %.2f us/tick (%lld objects near the ship at its end), "
                "minute %zu %.2f us/tick (%lld objects): ratio %.2fx (target <= 1.2x)\n",
                id.c_str(), minutes, (wall_ns() - start) / 1e9, first_us, static_cast<long long>(objects[0]), last + 1,
                last_us, static_cast<long long>(objects[last]), last_us / first_us);
    std::printf("      replay %zu bytes = %.0f bytes per simulated minute (target < 1 MiB); %s\n", bytes,
                double(bytes) / minutes,
                over_at < 0 ? "still playing at the end"
                            : ("the game ended at tick " + std::to_string(over_at) + " (minute " +
                               std::to_string(over_at / minute + 1) + "): later minutes are not compared")
                                  .c_str());
}

struct child_result {
    double wall_ms = 0;
    double cpu_ms = 0;  // user + system
    long maxrss_kb = 0;
    int status = -1;
};

// Runs argv to its end with stdout and stderr to /dev/null.
child_result run_child(const std::vector<std::string>& args)
{
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    child_result r;
    std::int64_t t0 = wall_ns();
    pid_t pid = 0;
    if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) {
        posix_spawn_file_actions_destroy(&actions);
        return r;
    }
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    r.wall_ms = (wall_ns() - t0) / 1e6;
    r.maxrss_kb = usage.ru_maxrss;
    auto ms = [](const timeval& t) { return t.tv_sec * 1e3 + t.tv_usec / 1e3; };
    r.cpu_ms = ms(usage.ru_utime) + ms(usage.ru_stime);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    posix_spawn_file_actions_destroy(&actions);
    return r;
}

struct start_times {
    double wall_ms = 0, cpu_ms = 0;  // medians
    int status = 0;                  // of the last run
};

start_times median_start(const std::vector<std::string>& args, int runs)
{
    std::vector<double> wall, cpu;
    start_times out;
    run_child(args);  // the binary's pages in the page cache
    for (int i = 0; i < runs; ++i) {
        child_result r = run_child(args);
        out.status = r.status;
        wall.push_back(r.wall_ms);
        cpu.push_back(r.cpu_ms);
    }
    std::sort(wall.begin(), wall.end());
    std::sort(cpu.begin(), cpu.end());
    out.wall_ms = wall[wall.size() / 2];
    out.cpu_ms = cpu[cpu.size() / 2];
    return out;
}

// The first frame of the title screen (what a kiosk shows after a restart)
// on the null sink, and the first frame of each game at 1280x720 written
// raw to a file in /dev/shm (a sink that costs a copy, as a screen does;
// PNG encoding would dominate).
void startup(const std::string& relhell, int runs)
{
    char dir_template[] = "/dev/shm/relhell-bench-XXXXXX";
    if (!mkdtemp(dir_template)) std::strcpy(dir_template, "/tmp");
    std::string dir = dir_template;
    start_times reference = median_start({"/bin/true"}, runs);
    std::printf("  %-44s %7.2f ms wall, %6.2f ms CPU (the cost of starting any process)\n", "/bin/true",
                reference.wall_ms, reference.cpu_ms);
    struct row {
        const char* what;
        std::vector<std::string> args;
    } rows[] = {
        {"title screen 1280x720, --output null --frames 1",
         {relhell, "--output", "null", "--size", "1280x720", "--frames", "1", "--config", "/dev/null", "--data-dir",
          dir}},
        {"AdS first frame, --headless 1280x720 raw",
         {relhell, "--headless", "--game", "ads", "--ticks", "1", "--size", "1280x720", "--format", "xrgb8888",
          "--dump", dir + "/ads"}},
        {"dS first frame, --headless 1280x720 raw",
         {relhell, "--headless", "--game", "ds", "--ticks", "1", "--size", "1280x720", "--format", "xrgb8888",
          "--dump", dir + "/ds"}},
    };
    for (const row& r : rows) {
        start_times t = median_start(r.args, runs);
        std::printf("  %-44s %7.2f ms wall, %6.2f ms CPU (target <= 50 ms); %.1fx /bin/true's wall time%s\n", r.what,
                    t.wall_ms, t.cpu_ms, t.wall_ms / reference.wall_ms, t.status == 0 ? "" : "  [FAILED: non-zero exit]");
    }
    if (dir != "/tmp") std::system(("rm -rf " + dir).c_str());
}

// The 10-minute games run at the history's pace (the ship stays near its
// start); the third row lets the AdS ship run away at the default pace for
// one minute, where the world it generates keeps growing.
void peak_memory(const std::string& self)
{
    struct row {
        const char* id;
        std::int64_t ticks;
        const char* pace;
        const char* what;
    } rows[] = {{"ads", 10 * minute, "slow", "10-minute game"},
                {"ds", 10 * minute, "slow", "10-minute game"},
                {"ads", minute, "default", "1 minute at the default pace, the ship running away"}};
    for (const row& r : rows) {
        child_result base = run_child({self, "--child", r.id, "0", "1280x720", "600", r.pace});
        child_result game = run_child({self, "--child", r.id, std::to_string(r.ticks), "1280x720", "600", r.pace});
        std::printf("  %-3s %s, drawn at 1280x720 every 5 s: peak %.1f MB (target <= 24 MB); the same process for "
                    "0 ticks %.1f MB; %.1f s%s\n",
                    r.id, r.what, game.maxrss_kb / 1024.0, base.maxrss_kb / 1024.0, game.wall_ms / 1e3,
                    game.status == 0 ? "" : "  [FAILED: non-zero exit]");
    }
}

// The measured child: one game of TICKS ticks with the player's script,
// recorded, drawn every DRAW_EVERY ticks into a WxH canvas.
int child(const std::string& id, std::int64_t ticks, const std::string& size, int draw_every, bool slow)
{
    int w = 0, h = 0;
    if (std::sscanf(size.c_str(), "%dx%d", &w, &h) != 2) return 2;
    shell::settings s = endurance_settings(id, slow);
    std::unique_ptr<shell::game> g = app::built_in_games()(id);
    shell::input_script script = player_script(ticks);
    render::canvas canvas(w, h);
    render::painter p(canvas.view());
    g->reset(s, 1);
    app::draw_game_frame(p, *g);
    shell::replay_recorder recorder(shell::make_replay_header(s, id, 1));
    recorder.start(g->state_hash());
    for (std::int64_t t = 0; t < ticks; ++t) {
        input::tick_command c = script.at(t);
        g->step(c);
        recorder.record(c);
        if (recorder.hash_due()) recorder.record_hash(g->state_hash());
        if ((t + 1) % draw_every == 0) app::draw_game_frame(p, *g);
    }
    return shell::encode_replay(recorder.recorded()).empty() ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv)
{
    if (argc == 7 && std::strcmp(argv[1], "--child") == 0)
        return child(argv[2], std::atoll(argv[3]), argv[4], std::max(1, std::atoi(argv[5])),
                     std::strcmp(argv[6], "slow") == 0);
    std::string relhell = "build/relhell";
    int minutes = 60, runs = 9;
    bool startup_only = false, present_only = false;
    if (argc > 1 && std::strcmp(argv[argc - 1], "--startup-only") == 0) startup_only = true, --argc;
    else if (argc > 1 && std::strcmp(argv[argc - 1], "--present-only") == 0) present_only = true, --argc;
    for (int i = 1; i + 1 < argc; i += 2) {
        std::string a = argv[i];
        if (a == "--relhell") relhell = argv[i + 1];
        else if (a == "--minutes") minutes = std::max(2, std::atoi(argv[i + 1]));
        else if (a == "--runs") runs = std::max(1, std::atoi(argv[i + 1]));
        else return std::fprintf(stderr, "shell-bench: unknown option %s\n", argv[i]), 2;
    }
    if (startup_only) {
        std::printf("start-up of %s to its first presented frame (median of %d runs):\n", relhell.c_str(), runs);
        startup(relhell, runs);
        return 0;
    }
    if (present_only) {
        std::printf("present (thread CPU time per frame, median of 15 runs of 20 frames):\n");
        shell_bench::present_cost(1280, 720);
        return 0;
    }
    std::printf("shell benchmark\n");
    std::printf("history: %d simulated minutes of each game at 120 ticks/s, thread CPU time of game step plus "
                "replay recording;\n  a 1/3 s burst of thrust every 2.5 s turning through four directions, a shot every 5 s (the dS ship: a "
                "pilot that keeps the home star, a shot every 0.75 s); resources and hull at their "
                "maxima and simspeed at 1/4 of the default so that the game lasts the hour\n",
                minutes);
    for (const char* id : {"ads", "ds"}) history(id, minutes);
    std::printf("start-up of %s to its first presented frame, until the process exits (median of %d runs):\n",
                relhell.c_str(), runs);
    startup(relhell, runs);
    std::printf("peak memory (ru_maxrss of a child process, the game recorded as it is played):\n");
    peak_memory("/proc/self/exe");
    std::printf("present (thread CPU time per frame, median of 15 runs of 20 frames):\n");
    shell_bench::present_cost(1280, 720);
    return 0;
}
