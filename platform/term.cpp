// Terminal sink: the frame as half-block cells, and the keyboard in raw mode.
//
// Drives: any terminal (xterm-like, over SSH too) on out_fd, its keyboard on
// in_fd. Depends on: termios, TIOCGWINSZ, SIGWINCH, poll. Restores on exit
// (every way out, see restore.h): the termios of in_fd, the main screen
// (leaves the alternate screen), the cursor, auto-wrap, SGR attributes and
// the kitty keyboard mode.
#include "term.h"

#include <poll.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "restore.h"

namespace platform {
namespace {

constexpr char enter_screen[] = "\x1b[?1049h\x1b[?25l\x1b[?7l\x1b[0m\x1b[2J";
// The kitty keyboard protocol: push flags disambiguate | event types | all
// keys as codes, ask which flags took (the answer CSI ? 11 u tells the input
// decoder that releases will come; a terminal without the protocol ignores
// both and keeps the legacy encoding), and focus reports (a key whose release
// goes to another window is let go). Popped again on every way out.
constexpr char kitty_push[] = "\x1b[>11u\x1b[?u\x1b[?1004h";
constexpr char kitty_pop[] = "\x1b[?1004l\x1b[<u";
constexpr char leave_screen[] = "\x1b[0m\x1b[?7h\x1b[?25h\x1b[?1049l";

// What the undo action needs, kept outside the sink object so a signal
// handler can use it whatever state the sink is in.
struct saved_terminal {
    int in_fd = -1;
    int out_fd = -1;
    bool have_termios = false;
    bool kitty = false;  // the keyboard protocol was pushed
    termios original{};
};
saved_terminal saved;

std::atomic<bool> window_changed{false};
static_assert(std::atomic<bool>::is_always_lock_free);

void on_winch(int) { window_changed.store(true); }

// Async-signal-safe: write and tcsetattr only.
void undo_terminal(void*)
{
    if (saved.out_fd >= 0) {
        ssize_t ignored = saved.kitty ? write(saved.out_fd, kitty_pop, sizeof kitty_pop - 1) : 0;
        ignored = write(saved.out_fd, leave_screen, sizeof leave_screen - 1);
        (void)ignored;
    }
    if (saved.have_termios)
        tcsetattr(saved.in_fd, TCSANOW, &saved.original);
}

bool write_all(int fd, const char* data, std::size_t size)
{
    while (size > 0) {
        ssize_t n = write(fd, data, size);
        if (n > 0) {
            data += n;
            size -= static_cast<std::size_t>(n);
        } else if (n < 0 && errno == EAGAIN) {
            pollfd p{fd, POLLOUT, 0};
            poll(&p, 1, 100);
        } else if (!(n < 0 && errno == EINTR)) {
            return false;
        }
    }
    return true;
}

class term_output final : public term_sink {
public:
    term_output(const term_options& o) : options_(o)
    {
        saved.in_fd = o.in_fd;
        saved.out_fd = o.out_fd;
        saved.have_termios = o.in_fd >= 0 && isatty(o.in_fd) && tcgetattr(o.in_fd, &saved.original) == 0;
        undo_ = push_undo(undo_terminal, nullptr);
        if (saved.have_termios) {
            termios raw = saved.original;
            // Raw input: no echo, no line editing, Ctrl-C arrives as a key
            // (the game quits on it), no flow control; reads never block.
            raw.c_iflag &= ~static_cast<tcflag_t>(IGNBRK | BRKINT | PARMRK | ISTRIP | INLCR | IGNCR | ICRNL | IXON);
            raw.c_lflag &= ~static_cast<tcflag_t>(ECHO | ECHONL | ICANON | ISIG | IEXTEN);
            raw.c_cc[VMIN] = 0;
            raw.c_cc[VTIME] = 0;
            tcsetattr(o.in_fd, TCSANOW, &raw);
        }
        std::string hello = enter_screen;
        saved.kitty = o.kitty_keys && saved.have_termios;
        if (saved.kitty)
            hello += kitty_push;
        write_all(o.out_fd, hello.data(), hello.size());

        struct sigaction action {};
        action.sa_handler = on_winch;
        sigemptyset(&action.sa_mask);
        action.sa_flags = SA_RESTART;
        sigaction(SIGWINCH, &action, &old_winch_);
        window_changed.store(true);
        mode();
    }

    ~term_output() override
    {
        sigaction(SIGWINCH, &old_winch_, nullptr);
        drop_undo(undo_);
        undo_terminal(nullptr);
        saved = saved_terminal{};
    }

    host::video_mode mode() override
    {
        if (window_changed.exchange(false)) {
            winsize ws{};
            int cols = 80, rows = 24;
            if (ioctl(options_.out_fd, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0 && ws.ws_row > 0) {
                cols = ws.ws_col;
                rows = ws.ws_row;
            }
            if (cols != screen_.cols() || rows != screen_.rows())
                screen_.reset(cols, rows);
        }
        return {screen_.cols(), 2 * screen_.rows()};
    }

    void present(const render::image_view& frame) override
    {
        out_.clear();
        if (screen_.encode(frame, options_.colors, out_) > 0 && !write_all(options_.out_fd, out_.data(), out_.size()))
            screen_.reset(screen_.cols(), screen_.rows());  // unknown now: redraw everything next time
    }

    std::string banner() const override
    {
        const char* name = ttyname(options_.out_fd);
        return std::string("term ") + (name != nullptr ? name : "(not a tty)") + ": " + std::to_string(screen_.cols()) +
               "x" + std::to_string(screen_.rows()) + " cells, " + std::to_string(screen_.cols()) + "x" +
               std::to_string(2 * screen_.rows()) + " pixels, " +
               (options_.colors == term::color_mode::truecolor ? "24-bit colour" : "256 colours");
    }

    std::size_t read_keyboard(std::uint8_t* out, std::size_t size) override
    {
        if (!saved.have_termios || size == 0)
            return 0;
        ssize_t n = read(options_.in_fd, out, size);
        return n > 0 ? static_cast<std::size_t>(n) : 0;
    }

private:
    term_options options_;
    int undo_ = -1;
    struct sigaction old_winch_ {};
    term::screen_encoder screen_;
    std::string out_;
};

}  // namespace

term::color_mode detect_colors()
{
    const char* colorterm = std::getenv("COLORTERM");
    if (colorterm != nullptr && (std::strcmp(colorterm, "truecolor") == 0 || std::strcmp(colorterm, "24bit") == 0))
        return term::color_mode::truecolor;
    const char* term = std::getenv("TERM");
    if (term != nullptr && (std::strstr(term, "direct") != nullptr || std::strstr(term, "truecolor") != nullptr))
        return term::color_mode::truecolor;
    return term::color_mode::palette256;
}

std::unique_ptr<term_sink> open_term(const term_options& options, std::string& error)
{
    if (!isatty(options.out_fd)) {
        error = "terminal output: standard output is not a terminal";
        return nullptr;
    }
    if (saved.out_fd >= 0) {
        error = "terminal output: already open";
        return nullptr;
    }
    return std::make_unique<term_output>(options);
}

}  // namespace platform
