// Virtual console: graphics mode, keyboard off, VT switching by signals.
//
// Drives: the VT the game was started on (/dev/ttyN). Depends on: the kd.h and
// vt.h ioctls, termios, SIGUSR1/SIGUSR2. Restores on exit (every way out, see
// restore.h): KD mode (text), keyboard mode, VT mode (automatic switching),
// termios, the cursor. tools/relhell-restore-console does the same by hand
// after a SIGKILL.
#include "vt.h"

#include <fcntl.h>
#include <linux/kd.h>
#include <linux/vt.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "restore.h"

namespace platform {
namespace {

constexpr int release_signal = SIGUSR1;
constexpr int acquire_signal = SIGUSR2;

struct saved_vt {
    int fd = -1;
    bool own_fd = false;
    bool armed = false;  // the old modes are known: undo may set them
    int kd_mode = KD_TEXT;
    int kb_mode = K_XLATE;
    vt_mode mode{};
    bool have_termios = false;
    termios original{};
};
saved_vt saved;

std::atomic<int> switch_request{0};  // +1 acquire, -1 release
static_assert(std::atomic<int>::is_always_lock_free);

void on_release(int) { switch_request.store(-1); }
void on_acquire(int) { switch_request.store(+1); }

// Async-signal-safe: ioctl, tcsetattr and write only.
void undo_vt(void*)
{
    int fd = saved.fd;
    if (fd < 0 || !saved.armed)
        return;
    ioctl(fd, KDSETMODE, saved.kd_mode);
    ioctl(fd, KDSKBMODE, saved.kb_mode);
    ioctl(fd, VT_SETMODE, &saved.mode);
    if (saved.have_termios)
        tcsetattr(fd, TCSANOW, &saved.original);
    static const char show_cursor[] = "\x1b[?25h";
    ssize_t ignored = write(fd, show_cursor, sizeof show_cursor - 1);
    (void)ignored;
}

std::string failed(const char* call)
{
    return std::string("vt: ") + call + " failed: " + std::strerror(errno);
}

class vt_owner final : public vt_console {
public:
    ~vt_owner() override
    {
        drop_undo(undo_);
        undo_vt(nullptr);
        signal(release_signal, SIG_DFL);
        signal(acquire_signal, SIG_DFL);
        if (saved.own_fd)
            close(saved.fd);
        saved = saved_vt{};
    }

    bool start(std::string& error)
    {
        int fd = saved.fd;
        if (ioctl(fd, KDGETMODE, &saved.kd_mode) != 0)
            return error = failed("KDGETMODE"), false;
        if (ioctl(fd, KDGKBMODE, &saved.kb_mode) != 0)
            return error = failed("KDGKBMODE"), false;
        if (ioctl(fd, VT_GETMODE, &saved.mode) != 0)
            return error = failed("VT_GETMODE"), false;
        saved.have_termios = tcgetattr(fd, &saved.original) == 0;
        saved.armed = true;
        undo_ = push_undo(undo_vt, nullptr);

        struct sigaction action {};
        sigemptyset(&action.sa_mask);
        action.sa_flags = SA_RESTART;
        action.sa_handler = on_release;
        sigaction(release_signal, &action, nullptr);
        action.sa_handler = on_acquire;
        sigaction(acquire_signal, &action, nullptr);

        vt_mode mode{};
        mode.mode = VT_PROCESS;
        mode.relsig = release_signal;
        mode.acqsig = acquire_signal;
        if (ioctl(fd, VT_SETMODE, &mode) != 0)
            return error = failed("VT_SETMODE"), false;
        if (ioctl(fd, KDSETMODE, KD_GRAPHICS) != 0)
            return error = failed("KDSETMODE KD_GRAPHICS"), false;
        // Keys must never reach the shell under the game; the game reads
        // the keyboard through evdev instead.
        if (ioctl(fd, KDSKBMODE, K_OFF) != 0)
            return error = failed("KDSKBMODE K_OFF"), false;
        if (saved.have_termios) {
            termios raw = saved.original;
            raw.c_lflag &= ~static_cast<tcflag_t>(ECHO | ICANON);
            tcsetattr(fd, TCSANOW, &raw);
        }
        static const char hide_cursor[] = "\x1b[?25l";
        ssize_t ignored = write(fd, hide_cursor, sizeof hide_cursor - 1);
        (void)ignored;
        return true;
    }

    int poll(void (*release)(void*), void* context) override
    {
        int request = switch_request.exchange(0);
        if (request < 0 && active_) {
            if (release != nullptr)
                release(context);
            active_ = false;
            if (ioctl(saved.fd, VT_RELDISP, 1) != 0)  // allow the switch away
                std::fprintf(stderr, "relhell: %s\n", failed("VT_RELDISP 1").c_str());
            return -1;
        }
        if (request > 0 && !active_) {
            if (ioctl(saved.fd, VT_RELDISP, VT_ACKACQ) != 0)
                std::fprintf(stderr, "relhell: %s\n", failed("VT_RELDISP VT_ACKACQ").c_str());
            active_ = true;
            return +1;
        }
        return 0;
    }

    bool active() const override { return active_; }

private:
    int undo_ = -1;
    bool active_ = true;
};

}  // namespace

bool is_vt(int fd)
{
    char type = 0;
    return ioctl(fd, KDGKBTYPE, &type) == 0 && (type == KB_101 || type == KB_84);
}

std::unique_ptr<vt_console> open_vt(std::string& error)
{
    if (saved.fd >= 0) {
        error = "vt: already taken over";
        return nullptr;
    }
    int fd = STDIN_FILENO;
    bool own = false;
    if (!is_vt(fd)) {
        fd = open("/dev/tty", O_RDWR | O_CLOEXEC);
        own = fd >= 0;
        if (fd < 0 || !is_vt(fd)) {
            if (own)
                close(fd);
            error = "vt: not running on a Linux virtual console";
            return nullptr;
        }
    }
    saved.fd = fd;
    saved.own_fd = own;
    auto vt = std::make_unique<vt_owner>();
    if (!vt->start(error))
        return nullptr;  // the destructor puts back what was changed
    return vt;
}

}  // namespace platform
