// Hand-shake with the host around QEMU's screendump.
#include "host_sync.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>

namespace guest {

namespace {

constexpr const char* ack_port = "/dev/ttyS1";

// Raw mode: the acknowledgement is read byte by byte, and echoing it back would only
// fill the host's unread pipe.
void make_raw(int fd) {
    termios t{};
    if (tcgetattr(fd, &t) != 0) return;
    cfmakeraw(&t);
    tcsetattr(fd, TCSANOW, &t);
}

bool wait_for_line(int fd, const std::string& wanted, int timeout_ms) {
    using clock = std::chrono::steady_clock;
    const auto deadline = clock::now() + std::chrono::milliseconds(timeout_ms);
    std::string line;
    while (clock::now() < deadline) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock::now()).count();
        pollfd p{fd, POLLIN, 0};
        if (poll(&p, 1, static_cast<int>(left)) <= 0) continue;
        char c = 0;
        if (read(fd, &c, 1) != 1) continue;
        if (c == '\n' || c == '\r') {
            if (line == wanted) return true;
            line.clear();
        } else {
            line += c;
        }
    }
    return false;
}

}  // namespace

bool announce_screen(const std::string& tag, int width, int height, const pixel_layout& layout, std::uint32_t seed,
                     int timeout_ms) {
    const int fd = open(ack_port, O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) return false;
    make_raw(fd);
    tcflush(fd, TCIFLUSH);
    std::printf("SCREEN_READY %s %d %d %s %u end\n", tag.c_str(), width, height, layout_name(layout).c_str(),
                static_cast<unsigned>(seed));
    std::fflush(stdout);
    const bool acked = wait_for_line(fd, "ACK " + tag, timeout_ms);
    close(fd);
    return acked;
}

}  // namespace guest
