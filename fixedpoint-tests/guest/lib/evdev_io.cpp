// Small functions shared by the input device tests.
#include "evdev_io.h"

#include <dirent.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <chrono>
#include <thread>

namespace guest {

std::string event_node_in(const std::string& sys_dir) {
    for (int tries = 0; tries < 300; ++tries) {
        if (DIR* d = opendir(sys_dir.c_str())) {
            std::string node;
            while (const dirent* e = readdir(d))
                if (std::string(e->d_name).rfind("event", 0) == 0) node = std::string("/dev/input/") + e->d_name;
            closedir(d);
            if (!node.empty() && access(node.c_str(), R_OK) == 0) return node;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return "";
}

std::vector<input_event> read_frame(int fd, int timeout_ms) {
    std::vector<input_event> out;
    pollfd p{fd, POLLIN, 0};
    while (poll(&p, 1, timeout_ms) == 1) {
        input_event ev{};
        if (read(fd, &ev, sizeof ev) != static_cast<ssize_t>(sizeof ev)) break;
        if (ev.type == EV_SYN && ev.code == SYN_REPORT) return out;
        out.push_back(ev);
    }
    return out;
}

bool has_event(const std::vector<input_event>& events, int type, int code, int value) {
    for (const auto& e : events)
        if (e.type == type && e.code == code && e.value == value) return true;
    return false;
}

bool has_bit(int fd, int type, int bit) {
    unsigned char bits[KEY_MAX / 8 + 1] = {};
    if (ioctl(fd, EVIOCGBIT(type, sizeof bits), bits) < 0) return false;
    return (bits[bit / 8] >> (bit % 8)) & 1;
}

}  // namespace guest
