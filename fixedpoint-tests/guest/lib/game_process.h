// The game (/tests/relhell) as a process under test: started with its own arguments, stdin
// (the VT), environment and user, its --trace file read while it runs, stopped with a signal.
// Shared by the game-level device tests (guest_game*.cpp).
#pragma once

#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

namespace guest {

constexpr const char* game_binary = "/tests/relhell";

struct game_launch {
    std::vector<std::string> args;    // after the program name
    std::string stdin_path = "/dev/tty1";
    std::string log_path;             // stderr goes here, and stdout unless stdout_is_stdin
    bool stdout_is_stdin = false;     // the terminal sink: stdout is the VT of stdin
    // The VT becomes the game's controlling tty, as a login on it gives (a plain user needs
    // that for VT_SETMODE); its exit then hangs the VT up, as a logout does.
    bool controlling_tty = false;
    std::vector<std::string> env;     // NAME=VALUE, the whole environment
    int uid = -1;                     // >= 0: run as this user, in `groups` only
    std::vector<gid_t> groups;
};

class game_process {
public:
    ~game_process();
    // Starts the game; false with why when fork/exec failed.
    bool start(const game_launch& launch, std::string& why);
    // Waits up to timeout_ms for the game to end by itself; its wait status, or -1.
    int wait_exit(int timeout_ms);
    // Sends sig and waits up to timeout_ms; the wait status, or -1 (then it is killed).
    int stop(int sig, int timeout_ms);
    bool running();
    pid_t pid() const { return pid_; }

private:
    pid_t pid_ = -1;
    int status_ = -1;
};

// The lines of a growing --trace file, read as they come.
class trace_reader {
public:
    explicit trace_reader(std::string path) : path_(std::move(path)) {}
    // Reads what was appended since the last call; complete lines only.
    void update();
    const std::vector<std::string>& lines() const { return lines_; }
    // Waits up to timeout_ms until `count` lines are there; false when they are not.
    bool wait_lines(std::size_t count, int timeout_ms, const std::function<bool()>& alive);
    // Waits up to timeout_ms for a line from index `from` on that satisfies pred; its index,
    // or -1. The game must stay alive meanwhile (alive() false stops the wait).
    long wait_for(const std::function<bool(const std::string&)>& pred, std::size_t from, int timeout_ms,
                  const std::function<bool()>& alive);

private:
    std::string path_;
    std::string partial_;
    long offset_ = 0;
    std::vector<std::string> lines_;
};

// Parts of one live trace line (platform/live_trace.h).
bool trace_has_action(const std::string& line, const std::string& action);
bool trace_no_actions(const std::string& line);
bool trace_view(const std::string& line, const std::string& view);
bool trace_hold(const std::string& line);
// Stick x/y of the line; false when absent.
bool trace_stick(const std::string& line, int& x, int& y);
// The number after "key": in the line (e.g. "ship_pt"); NaN when absent.
double trace_number(const std::string& line, const std::string& key);
// How many times `action` goes from not held to held over lines[from, to).
int trace_presses(const std::vector<std::string>& lines, const std::string& action, std::size_t from, std::size_t to);

// An empty configuration directory with relhell.conf holding `text`; the env for it
// (HOME, XDG_CONFIG_HOME, XDG_DATA_HOME, PATH).
std::vector<std::string> game_env(const std::string& dir, const std::string& conf_text);

// Milliseconds since an arbitrary start (CLOCK_MONOTONIC).
long long now_ms();
void sleep_ms(int ms);

}  // namespace guest

namespace guest {
// The whole file as text ("" when unreadable), for failure lines and logs.
std::string read_all_text(const std::string& path);
}  // namespace guest
