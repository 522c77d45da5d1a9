#include "game_process.h"

#include <fcntl.h>
#include <grp.h>
#include <sys/prctl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>

#include "report.h"

namespace guest {

long long now_ms() {
    timespec t{};
    clock_gettime(CLOCK_MONOTONIC, &t);
    return static_cast<long long>(t.tv_sec) * 1000 + t.tv_nsec / 1000000;
}

void sleep_ms(int ms) {
    timespec t{ms / 1000, static_cast<long>(ms % 1000) * 1000000};
    while (nanosleep(&t, &t) != 0 && errno == EINTR) {
    }
}

game_process::~game_process() {
    if (running()) stop(SIGKILL, 2000);
}

bool game_process::start(const game_launch& launch, std::string& why) {
    std::vector<char*> argv{const_cast<char*>(game_binary)};
    for (const std::string& a : launch.args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::vector<char*> envp;
    for (const std::string& e : launch.env) envp.push_back(const_cast<char*>(e.c_str()));
    envp.push_back(nullptr);
    pid_ = fork();
    if (pid_ < 0) return why = errno_text("fork"), false;
    if (pid_ == 0) {
        // No session of its own: as under a login shell, the VT is not the game's controlling
        // tty, so its exit does not hang up the VT for everyone else holding it open.
        if (launch.controlling_tty) setsid();
        else setpgid(0, 0);
        int in = open(launch.stdin_path.c_str(), O_RDWR | (launch.controlling_tty ? 0 : O_NOCTTY));
        int out = open(launch.log_path.empty() ? "/dev/null" : launch.log_path.c_str(),
                       O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (in < 0 || out < 0) _exit(126);
        dup2(in, 0);
        dup2(launch.stdout_is_stdin ? in : out, 1);
        dup2(out, 2);
        if (launch.uid >= 0) {
            const gid_t primary = static_cast<gid_t>(launch.uid);
            if (setgroups(launch.groups.size(), launch.groups.data()) != 0 || setgid(primary) != 0 ||
                setuid(static_cast<uid_t>(launch.uid)) != 0)
                _exit(125);
        }
        // The game dies with the test (a test killed by its time limit leaves no game behind to
        // grab the next test's devices). Set after the user change, which clears it.
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        execve(game_binary, argv.data(), envp.data());
        std::fprintf(stderr, "cannot run %s: %s\n", game_binary, std::strerror(errno));
        _exit(127);
    }
    status_ = -1;
    return true;
}

bool game_process::running() {
    if (pid_ <= 0) return false;
    int st = 0;
    pid_t r = waitpid(pid_, &st, WNOHANG);
    if (r == pid_) {
        status_ = st;
        pid_ = -1;
        return false;
    }
    return r == 0;
}

int game_process::wait_exit(int timeout_ms) {
    const long long end = now_ms() + timeout_ms;
    while (running() && now_ms() < end) sleep_ms(10);
    return pid_ > 0 ? -1 : status_;
}

int game_process::stop(int sig, int timeout_ms) {
    if (pid_ > 0) kill(pid_, sig);
    const int st = wait_exit(timeout_ms);
    if (st == -1 && pid_ > 0) {
        kill(pid_, SIGKILL);
        waitpid(pid_, nullptr, 0);
        pid_ = -1;
    }
    return st;
}

void trace_reader::update() {
    int fd = open(path_.c_str(), O_RDONLY);
    if (fd < 0) return;
    char buf[65536];
    for (;;) {
        ssize_t n = pread(fd, buf, sizeof buf, offset_);
        if (n <= 0) break;
        offset_ += n;
        partial_.append(buf, static_cast<std::size_t>(n));
    }
    close(fd);
    std::size_t start = 0, nl;
    while ((nl = partial_.find('\n', start)) != std::string::npos) {
        lines_.push_back(partial_.substr(start, nl - start));
        start = nl + 1;
    }
    partial_.erase(0, start);
}

long trace_reader::wait_for(const std::function<bool(const std::string&)>& pred, std::size_t from, int timeout_ms,
                            const std::function<bool()>& alive) {
    const long long end = now_ms() + timeout_ms;
    for (;;) {
        update();
        for (std::size_t i = from; i < lines_.size(); ++i)
            if (pred(lines_[i])) return static_cast<long>(i);
        from = std::max(from, lines_.size());
        if (now_ms() >= end || (alive && !alive())) return -1;
        sleep_ms(5);
    }
}

bool trace_reader::wait_lines(std::size_t count, int timeout_ms, const std::function<bool()>& alive) {
    const long long end = now_ms() + timeout_ms;
    for (;;) {
        update();
        if (lines_.size() >= count) return true;
        if (now_ms() >= end || (alive && !alive())) return false;
        sleep_ms(5);
    }
}

namespace {

std::string actions_of(const std::string& line) {
    const std::size_t at = line.find("\"actions\":[");
    if (at == std::string::npos) return "";
    const std::size_t end = line.find(']', at);
    return line.substr(at + 11, end == std::string::npos ? std::string::npos : end - at - 11);
}

}  // namespace

bool trace_has_action(const std::string& line, const std::string& action) {
    return actions_of(line).find("\"" + action + "\"") != std::string::npos;
}

bool trace_no_actions(const std::string& line) { return line.find("\"actions\":[]") != std::string::npos; }

bool trace_view(const std::string& line, const std::string& view) {
    return line.find("\"view\":\"" + view + "\"") != std::string::npos;
}

bool trace_hold(const std::string& line) { return line.find("\"hold\":true") != std::string::npos; }

bool trace_stick(const std::string& line, int& x, int& y) {
    const std::size_t at = line.find("\"stick\":[");
    return at != std::string::npos && std::sscanf(line.c_str() + at + 9, "%d,%d", &x, &y) == 2;
}

double trace_number(const std::string& line, const std::string& key) {
    const std::size_t at = line.find("\"" + key + "\":");
    if (at == std::string::npos) return std::nan("");
    char* end = nullptr;
    const char* s = line.c_str() + at + key.size() + 3;
    double v = std::strtod(s, &end);
    return end == s ? std::nan("") : v;
}

int trace_presses(const std::vector<std::string>& lines, const std::string& action, std::size_t from, std::size_t to) {
    int presses = 0;
    bool held = from > 0 && from - 1 < lines.size() && trace_has_action(lines[from - 1], action);
    for (std::size_t i = from; i < to && i < lines.size(); ++i) {
        const bool now = trace_has_action(lines[i], action);
        if (now && !held) ++presses;
        held = now;
    }
    return presses;
}

std::vector<std::string> game_env(const std::string& dir, const std::string& conf_text) {
    mkdir(dir.c_str(), 0755);
    mkdir((dir + "/relhell").c_str(), 0755);
    mkdir((dir + "/data").c_str(), 0755);
    std::ofstream(dir + "/relhell/relhell.conf") << conf_text;
    // A plain user must be able to read it and write high scores and replays.
    chmod(dir.c_str(), 0777);
    chmod((dir + "/relhell").c_str(), 0755);
    chmod((dir + "/data").c_str(), 0777);
    chmod((dir + "/relhell/relhell.conf").c_str(), 0644);
    return {"PATH=/bin:/sbin", "HOME=" + dir, "XDG_CONFIG_HOME=" + dir, "XDG_DATA_HOME=" + dir + "/data", "TERM=linux"};
}

}  // namespace guest

namespace guest {
std::string read_all_text(const std::string& path) {
    std::ifstream in(path);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (char& c : text)
        if (c == '\n') c = ' ';
    return text;
}
}  // namespace guest
