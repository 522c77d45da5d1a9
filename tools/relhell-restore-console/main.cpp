// relhell-restore-console: puts a Linux virtual console back into text mode
// after the game was killed with SIGKILL (the one way out it cannot catch),
// e.g. from a service manager's stop hook: ExecStopPost=relhell-restore-console /dev/tty1
//
// It sets text mode (KDSETMODE KD_TEXT), the Unicode keyboard (KDSKBMODE
// K_UNICODE, or K_XLATE with --xlate), automatic VT switching (VT_SETMODE
// VT_AUTO), sane line settings (canonical input, echo, signals, CR/NL
// handling), and shows the cursor. A DRM screen needs nothing here: the
// kernel gives the display back to the console when the killed process's
// card file closes.
#include <fcntl.h>
#include <linux/kd.h>
#include <linux/vt.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

namespace {

int fail(const std::string& device, const char* call)
{
    std::fprintf(stderr, "relhell-restore-console: %s on %s failed: %s\n", call, device.c_str(), std::strerror(errno));
    return 1;
}

bool is_vt(int fd)
{
    char type = 0;
    return ioctl(fd, KDGKBTYPE, &type) == 0;
}

int restore(int fd, const std::string& device, int kb_mode)
{
    if (!is_vt(fd)) {
        std::fprintf(stderr, "relhell-restore-console: %s is not a Linux virtual console\n", device.c_str());
        return 1;
    }
    if (ioctl(fd, KDSETMODE, KD_TEXT) != 0)
        return fail(device, "KDSETMODE KD_TEXT");
    if (ioctl(fd, KDSKBMODE, kb_mode) != 0)
        return fail(device, "KDSKBMODE");
    vt_mode automatic{};
    automatic.mode = VT_AUTO;
    if (ioctl(fd, VT_SETMODE, &automatic) != 0)
        return fail(device, "VT_SETMODE VT_AUTO");
    termios t{};
    if (tcgetattr(fd, &t) == 0) {
        t.c_lflag |= ICANON | ECHO | ECHOE | ECHOK | ISIG | IEXTEN;
        t.c_iflag |= ICRNL | BRKINT;
        t.c_oflag |= OPOST | ONLCR;
        if (tcsetattr(fd, TCSANOW, &t) != 0)
            return fail(device, "tcsetattr");
    }
    static const char show[] = "\x1b[0m\x1b[?25h";
    if (write(fd, show, sizeof show - 1) < 0)
        return fail(device, "write");
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    int kb_mode = K_UNICODE;
    std::string device;
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        if (arg == "--xlate") {
            kb_mode = K_XLATE;
        } else if (arg == "--help") {
            std::puts("usage: relhell-restore-console [--xlate] [/dev/ttyN]  (default: standard input, else /dev/tty0)");
            return 0;
        } else if (!arg.empty() && arg[0] != '-' && device.empty()) {
            device = arg;
        } else {
            std::fprintf(stderr, "relhell-restore-console: unknown argument '%s' (see --help)\n", arg.c_str());
            return 2;
        }
    }
    if (device.empty() && is_vt(STDIN_FILENO))
        return restore(STDIN_FILENO, "standard input", kb_mode);
    if (device.empty())
        device = "/dev/tty0";
    int fd = open(device.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (fd < 0)
        return fail(device, "open");
    int status = restore(fd, device, kb_mode);
    close(fd);
    return status;
}
