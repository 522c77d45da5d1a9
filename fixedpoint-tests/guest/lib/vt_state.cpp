// What a program must give back to the virtual terminal it borrowed.
#include "vt_state.h"

#include <fcntl.h>
#include <linux/kd.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>

#include "report.h"

namespace guest {

namespace {

// Names the termios fields that differ (a console program changes iflag, lflag and VMIN/VTIME).
std::string termios_difference(const termios& a, const termios& b) {
    std::string out;
    if (a.c_iflag != b.c_iflag) out += "c_iflag ";
    if (a.c_oflag != b.c_oflag) out += "c_oflag ";
    if (a.c_cflag != b.c_cflag) out += "c_cflag ";
    if (a.c_lflag != b.c_lflag) out += "c_lflag ";
    if (std::memcmp(a.c_cc, b.c_cc, sizeof a.c_cc) != 0) out += "c_cc ";
    return out;
}

}  // namespace

bool read_vt_state(const std::string& tty_path, vt_state& out, std::string& why) {
    const int fd = open(tty_path.c_str(), O_RDONLY | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) return why = errno_text(tty_path), false;
    bool ok = ioctl(fd, KDGETMODE, &out.display_mode) == 0;
    if (!ok) why = errno_text("KDGETMODE");
    if (ok && !(ok = ioctl(fd, KDGKBMODE, &out.keyboard_mode) == 0)) why = errno_text("KDGKBMODE");
    if (ok && !(ok = tcgetattr(fd, &out.tio) == 0)) why = errno_text("tcgetattr");
    close(fd);
    return ok;
}

bool write_vt_state(const std::string& tty_path, const vt_state& state, std::string& why) {
    const int fd = open(tty_path.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) return why = errno_text(tty_path), false;
    bool ok = ioctl(fd, KDSETMODE, state.display_mode) == 0;
    if (!ok) why = errno_text("KDSETMODE");
    if (ok && !(ok = ioctl(fd, KDSKBMODE, state.keyboard_mode) == 0)) why = errno_text("KDSKBMODE");
    if (ok && !(ok = tcsetattr(fd, TCSANOW, &state.tio) == 0)) why = errno_text("tcsetattr");
    close(fd);
    return ok;
}

std::string vt_difference(const vt_state& before, const vt_state& after) {
    std::string out;
    if (before.display_mode != after.display_mode)
        out += "display mode " + std::to_string(after.display_mode) + " (was " + std::to_string(before.display_mode) +
               ") ";
    if (before.keyboard_mode != after.keyboard_mode)
        out += "keyboard mode " + std::to_string(after.keyboard_mode) + " (was " +
               std::to_string(before.keyboard_mode) + ") ";
    const std::string tio = termios_difference(before.tio, after.tio);
    if (!tio.empty()) out += "termios " + tio;
    if (!out.empty()) out.pop_back();
    return out;
}

bool save_vt_state(const std::string& file, const vt_state& state) {
    FILE* f = std::fopen(file.c_str(), "wb");
    if (!f) return false;
    const bool ok = std::fwrite(&state, sizeof state, 1, f) == 1;
    return std::fclose(f) == 0 && ok;
}

bool load_vt_state(const std::string& file, vt_state& state) {
    FILE* f = std::fopen(file.c_str(), "rb");
    if (!f) return false;
    const bool ok = std::fread(&state, sizeof state, 1, f) == 1 && std::fgetc(f) == EOF;
    std::fclose(f);
    return ok;
}

}  // namespace guest
