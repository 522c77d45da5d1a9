// The game's own frame sinks on real screens: the demonstration scene (a pure function of seed
// and frame number, one tick per frame with --frames) drawn by /tests/relhell through its fbdev
// or DRM sink must be, byte for byte, its headless raw rendering of the same frame; the screen
// memory read back here and the host's QMP screendump are both compared.
//
//   guest-gamescreen fb TAG     /dev/fb0; the game exits after its last frame and the picture
//                                stays (the VT is held in graphics mode here, so fbcon keeps off)
//   guest-gamescreen drm TAG    /dev/dri/card0; the DRM sink gives the CRTC back when it
//                                exits, so the game is stopped (SIGSTOP) mid-run with its
//                                picture up and the frame on screen is told by its dumps
// The host is told "SCREEN_READY game-SINK-TAG-fN W H LAYOUT SEED end" and compares its
// screendump with headless frame N (DRM: N, N+1 or N+2, the frames in flight when stopped).
#include <fcntl.h>
#include <linux/fb.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "lib/console.h"
#include "lib/game_process.h"
#include "lib/host_sync.h"
#include "lib/pattern.h"
#include "lib/report.h"

namespace {

using guest::check;
constexpr std::uint32_t seed = 7;
constexpr int fb_frames = 30;

std::string frame_file(const std::string& dir, int n) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame-%06d.raw", n);
    return dir + name;
}

std::vector<std::uint8_t> read_all(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Runs the game to the end with args; true when it exited with 0.
bool run_game(const std::vector<std::string>& args, const std::string& log, std::string& why) {
    guest::game_process g;
    guest::game_launch l;
    l.args = args;
    l.stdin_path = "/dev/null";
    l.log_path = log;
    l.env = guest::game_env("/tmp/screen-home", "");
    if (!g.start(l, why)) return false;
    const int st = g.wait_exit(120000);
    if (st == -1) return why = "did not finish in 120 s", g.stop(SIGKILL, 1000), false;
    if (WIFEXITED(st) && WEXITSTATUS(st) == 0) return true;
    why = "wait status " + std::to_string(st) + ": " + guest::read_all_text(log);
    return false;
}

// Headless frames 0..frames-1 of the demonstration scene, raw in `format`, into dir.
// dump_every: the frames kept (0, K, 2K, ...); a screen's worth each, and tmpfs is small.
bool headless(const std::string& dir, int width, int height, const std::string& format, int frames, int dump_every,
              std::string& why) {
    return run_game({"--demo", "--output", "raw", "--raw-format", format, "--size",
                     std::to_string(width) + "x" + std::to_string(height), "--frames", std::to_string(frames), "--seed",
                     std::to_string(seed), "--dump-dir", dir, "--dump-every", std::to_string(dump_every)},
                    dir + ".log", why);
}

struct fb_info {
    fb_var_screeninfo var{};
    fb_fix_screeninfo fix{};
    std::string format;
};

bool query_fb(fb_info& info, std::string& why) {
    int fd = open("/dev/fb0", O_RDONLY | O_CLOEXEC);
    if (fd < 0) return why = guest::errno_text("/dev/fb0"), false;
    const bool ok = ioctl(fd, FBIOGET_VSCREENINFO, &info.var) == 0 && ioctl(fd, FBIOGET_FSCREENINFO, &info.fix) == 0;
    close(fd);
    if (!ok) return why = guest::errno_text("FBIOGET_*SCREENINFO"), false;
    info.format = info.var.bits_per_pixel == 32 ? "xrgb8888" : info.var.bits_per_pixel == 16 ? "rgb565" : "";
    if (info.format.empty()) return why = std::to_string(info.var.bits_per_pixel) + " bpp", false;
    return true;
}

// The visible picture in fb memory (the page shown, rows without their padding).
std::vector<std::uint8_t> read_fb(const fb_info& info) {
    std::vector<std::uint8_t> all = read_all("/dev/fb0");
    const std::size_t row = static_cast<std::size_t>(info.var.xres) * info.var.bits_per_pixel / 8;
    std::vector<std::uint8_t> out;
    for (std::size_t y = 0; y < info.var.yres; ++y) {
        const std::size_t at = (y + info.var.yoffset) * info.fix.line_length + info.var.xoffset * info.var.bits_per_pixel / 8;
        if (at + row > all.size()) return {};
        out.insert(out.end(), all.begin() + static_cast<long>(at), all.begin() + static_cast<long>(at + row));
    }
    return out;
}

guest::pixel_layout layout_of(const std::string& format) {
    guest::pixel_layout l{};
    guest::layout_from_name(format, l);
    return l;
}

int test_fb(const std::string& tag) {
    const std::string name = "game-fb-" + tag;
    guest::graphics_mode hold;
    if (!check(hold.active(), name + ".vt-graphics", hold.error())) return 1;
    fb_info info;
    std::string why;
    if (!check(query_fb(info, why), name + ".geometry", why)) return 1;
    const int w = static_cast<int>(info.var.xres), h = static_cast<int>(info.var.yres);
    std::printf("INFO %s: %dx%d %s, line_length %u\n", name.c_str(), w, h, info.format.c_str(), info.fix.line_length);
    const std::string want_dir = "/tmp/" + name + "-headless", got_dir = "/tmp/" + name;
    if (!check(headless(want_dir, w, h, info.format, fb_frames, fb_frames - 1, why), name + ".headless-renders", why)) return 1;
    // --no-console: the VT is held here; the game's own VT handling has tests of its own.
    if (!check(run_game({"--demo", "--output", "fb", "--no-console", "--frames", std::to_string(fb_frames), "--seed",
                         std::to_string(seed), "--dump-dir", got_dir, "--dump-every", std::to_string(fb_frames - 1)},
                        "/out/" + name + ".log", why),
               name + ".game-runs", why))
        return 1;
    const std::vector<std::uint8_t> want = read_all(frame_file(want_dir, fb_frames - 1));
    const std::vector<std::uint8_t> screen = read_fb(info);
    check(!want.empty() && screen == want, name + ".fb-readback-equals-headless",
          "read back " + std::to_string(screen.size()) + " bytes, headless " + std::to_string(want.size()) +
              (screen.size() == want.size() ? ", contents differ" : ""));
    check(read_all(frame_file(got_dir, fb_frames - 1)) == want, name + ".game-dump-equals-headless",
          "the game's own read-back of its last frame differs");
    const std::string screen_tag = name + "-f" + std::to_string(fb_frames - 1);
    check(guest::announce_screen(screen_tag, w, h, layout_of(info.format), seed), name + ".host-ack",
          "no ACK for the screendump");
    return guest::exit_status();
}

// The highest frame number whose dump is complete (its sidecar, written last, holds its whole
// line), or -1.
int last_dumped(const std::string& dir) {
    int n = -1;
    for (;;) {
        const std::vector<std::uint8_t> sidecar = read_all(frame_file(dir, n + 1) + ".geometry");
        if (sidecar.empty() || sidecar.back() != '\n') return n;
        ++n;
    }
}

int test_drm(const std::string& tag) {
    const std::string name = "game-drm-" + tag;
    guest::graphics_mode hold;
    if (!check(hold.active(), name + ".vt-graphics", hold.error())) return 1;
    const std::string got_dir = "/tmp/" + name;
    guest::game_process g;
    guest::game_launch l;
    l.args = {"--demo", "--output", "drm", "--no-console", "--frames", "100000", "--seed", std::to_string(seed),
              "--dump-dir", got_dir};
    l.stdin_path = "/dev/null";
    l.log_path = "/out/" + name + ".log";
    l.env = guest::game_env("/tmp/screen-home", "");
    std::string why;
    if (!check(g.start(l, why), name + ".game-starts", why)) return 1;
    const long long end = guest::now_ms() + 60000;
    while (last_dumped(got_dir) < 10 && g.running() && guest::now_ms() < end) guest::sleep_ms(20);
    if (!check(last_dumped(got_dir) >= 10, name + ".game-draws",
               "frames dumped: " + std::to_string(last_dumped(got_dir) + 1) + "; " + guest::read_all_text(l.log_path))) {
        g.stop(SIGKILL, 1000);
        return 1;
    }
    kill(g.pid(), SIGSTOP);
    guest::sleep_ms(100);
    const int n = last_dumped(got_dir);
    std::string banner = guest::read_all_text(got_dir + "/banner.txt");
    std::printf("INFO %s: stopped after frame %d; %s\n", name.c_str(), n, banner.c_str());
    int w = 0, h = 0;
    std::ifstream geometry(frame_file(got_dir, n) + ".geometry");
    std::string word;
    while (geometry >> word) {
        if (word.rfind("width=", 0) == 0) w = std::stoi(word.substr(6));
        if (word.rfind("height=", 0) == 0) h = std::stoi(word.substr(7));
    }
    const std::string want_dir = "/tmp/" + name + "-headless";
    bool ok = check(w > 0 && h > 0 && headless(want_dir, w, h, "xrgb8888", n + 1, n, why), name + ".headless-renders", why);
    if (ok)
        check(read_all(frame_file(got_dir, n)) == read_all(frame_file(want_dir, n)), name + ".readback-equals-headless",
              "frame " + std::to_string(n) + " read back from the dumb buffer differs");
    check(guest::announce_screen(name + "-f" + std::to_string(n), w, h, guest::xrgb8888, seed), name + ".host-ack",
          "no ACK for the screendump");
    kill(g.pid(), SIGCONT);
    const int st = g.stop(SIGTERM, 15000);
    check(st != -1 && ((WIFEXITED(st) && WEXITSTATUS(st) == 0) || (WIFSIGNALED(st) && WTERMSIG(st) == SIGTERM)),
          name + ".game-ends-on-sigterm", "wait status " + std::to_string(st));
    return guest::exit_status();
}

}  // namespace

int main(int argc, char** argv) {
    const std::string what = argc == 3 ? argv[1] : "";
    if (what == "fb") return test_fb(argv[2]);
    if (what == "drm") return test_drm(argv[2]);
    std::fprintf(stderr, "usage: guest-gamescreen fb|drm TAG\n");
    return 2;
}
