// Host side of the device tests' screen checks: takes a QEMU screendump over QMP, and compares
// a dump pixel for pixel with the test picture the guest says it put on the screen.
//
//   rh-screencheck screendump QMP_SOCKET OUT.ppm
//   rh-screencheck compare DUMP.ppm WIDTH HEIGHT LAYOUT SEED TAG    prints PASS/FAIL TAG.screendump
//   rh-screencheck compare-ppm DUMP.ppm EXPECTED.ppm TAG [TOLERANCE]
//       the same against any picture (a headless rendering): PASS when no channel of any pixel
//       differs by more than TOLERANCE (default 0)
//   rh-screencheck compare-raw DUMP.ppm WIDTH HEIGHT LAYOUT TAG RAW...
//       the same against raw frames of the game's headless rendering (LAYOUT xrgb8888 or
//       rgb565, rows of WIDTH pixels, no padding), widened to 8 bits as QEMU shows them:
//       PASS when the screen equals one of them exactly, saying which
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "lib/pattern.h"
#include "lib/report.h"

namespace {

// Reads QMP replies until one that answers a command ("return" or "error"); false on
// timeout or a closed socket. Asynchronous events in between are skipped.
bool await_reply(int fd, std::string& reply) {
    std::string line;
    char c = 0;
    while (read(fd, &c, 1) == 1) {
        if (c != '\n') {
            line += c;
            continue;
        }
        if (line.find("\"return\"") != std::string::npos || line.find("\"error\"") != std::string::npos) {
            reply = line;
            return true;
        }
        line.clear();
    }
    return false;
}

bool send_command(int fd, const std::string& json, std::string& reply) {
    const std::string out = json + "\n";
    if (write(fd, out.data(), out.size()) != static_cast<ssize_t>(out.size())) return false;
    return await_reply(fd, reply);
}

int screendump(const std::string& socket_path, const std::string& file) {
    const int fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    if (fd < 0 || socket_path.size() >= sizeof addr.sun_path) return 1;
    std::memcpy(addr.sun_path, socket_path.c_str(), socket_path.size() + 1);
    const timeval limit{10, 0};
    setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &limit, sizeof limit);
    if (connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
        std::fprintf(stderr, "rh-screencheck: cannot connect to QMP at %s: %s\n", socket_path.c_str(),
                     std::strerror(errno));
        return 1;
    }
    std::string reply;
    // The greeting comes first; it has no "return", so skip it by reading the capabilities reply.
    const bool ok = send_command(fd, R"({"execute":"qmp_capabilities"})", reply) &&
                    send_command(fd, R"({"execute":"screendump","arguments":{"filename":")" + file + R"("}})", reply);
    close(fd);
    if (!ok || reply.find("\"return\"") == std::string::npos) {
        std::fprintf(stderr, "rh-screencheck: screendump to %s failed: %s\n", file.c_str(), reply.c_str());
        return 1;
    }
    return 0;
}

struct ppm {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;
};

// Binary PPM (P6, maxval 255) as QEMU writes it; false with why on anything else.
bool read_ppm(const std::string& path, ppm& out, std::string& why) {
    std::ifstream in(path, std::ios::binary);
    std::string magic;
    int maxval = 0;
    if (!(in >> magic >> out.width >> out.height >> maxval) || magic != "P6" || maxval != 255 || out.width <= 0 ||
        out.height <= 0 || out.width > 16384 || out.height > 16384) {
        why = path + ": not a P6 PPM with maxval 255";
        return false;
    }
    in.get();
    out.rgb.resize(static_cast<std::size_t>(out.width) * out.height * 3);
    if (!in.read(reinterpret_cast<char*>(out.rgb.data()), static_cast<std::streamsize>(out.rgb.size()))) {
        why = path + ": truncated pixel data";
        return false;
    }
    return true;
}

int compare(const std::string& path, int width, int height, const std::string& layout_text, unsigned seed,
            const std::string& tag) {
    const std::string name = tag + ".screendump";
    guest::pixel_layout layout{};
    if (!layout_from_name(layout_text, layout)) return guest::check(false, name, "unknown layout " + layout_text), 1;
    ppm dump;
    std::string why;
    if (!read_ppm(path, dump, why)) return guest::check(false, name, why), 1;
    if (dump.width != width || dump.height != height)
        return guest::check(false, name,
                            "screen is " + std::to_string(dump.width) + "x" + std::to_string(dump.height) +
                                ", picture " + std::to_string(width) + "x" + std::to_string(height)),
               1;
    long differing = 0;
    std::string first;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const auto want = guest::shown(guest::pattern(x, y, seed), layout);
            const std::uint8_t* p = &dump.rgb[(static_cast<std::size_t>(y) * width + x) * 3];
            const guest::rgb got{p[0], p[1], p[2]};
            if (got == want) continue;
            if (differing++ == 0) {
                char text[96];
                std::snprintf(text, sizeof text, "at (%d,%d) %02x%02x%02x, wanted %02x%02x%02x", x, y, got.r, got.g,
                              got.b, want.r, want.g, want.b);
                first = text;
            }
        }
    }
    guest::check(differing == 0, name, std::to_string(differing) + " pixels differ, first " + first);
    return guest::exit_status();
}

int compare_ppm(const std::string& dump_path, const std::string& expected_path, const std::string& tag,
                int tolerance) {
    const std::string name = tag + ".screendump";
    ppm dump, expected;
    std::string why;
    if (!read_ppm(dump_path, dump, why) || !read_ppm(expected_path, expected, why))
        return guest::check(false, name, why), 1;
    if (dump.width != expected.width || dump.height != expected.height)
        return guest::check(false, name, "screen is " + std::to_string(dump.width) + "x" + std::to_string(dump.height) +
                                             ", expected " + std::to_string(expected.width) + "x" +
                                             std::to_string(expected.height)),
               1;
    long differing = 0;
    int worst = 0;
    for (std::size_t i = 0; i < dump.rgb.size(); i += 3) {
        int pixel_worst = 0;
        for (std::size_t c = 0; c < 3; ++c)
            pixel_worst = std::max(pixel_worst, std::abs(int{dump.rgb[i + c]} - int{expected.rgb[i + c]}));
        if (pixel_worst > tolerance) ++differing;
        worst = std::max(worst, pixel_worst);
    }
    guest::check(differing == 0, name,
                 std::to_string(differing) + " pixels off by more than " + std::to_string(tolerance) + " (worst " +
                     std::to_string(worst) + ")");
    return guest::exit_status();
}

// One packed pixel of `layout` as the display shows it: each channel widened to 8 bits by
// repeating its top bits.
guest::rgb unpack(std::uint32_t v, const guest::pixel_layout& l) {
    auto widen = [v](int offset, int length) {
        std::uint32_t c = (v >> offset) & ((1u << length) - 1);
        c <<= 8 - length;
        return static_cast<std::uint8_t>(c | (c >> length));
    };
    return {widen(l.red_offset, l.red_length), widen(l.green_offset, l.green_length),
            widen(l.blue_offset, l.blue_length)};
}

// Pixels of the screendump that differ from the raw frame at `path`; -1 when unreadable.
long raw_differences(const ppm& dump, const std::string& path, const guest::pixel_layout& layout, std::string& first) {
    const std::size_t bytes = static_cast<std::size_t>(layout.bits_per_pixel / 8);
    std::ifstream in(path, std::ios::binary);
    std::vector<std::uint8_t> raw(static_cast<std::size_t>(dump.width) * dump.height * bytes);
    if (!in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size()))) return -1;
    long differing = 0;
    for (std::size_t i = 0; i < static_cast<std::size_t>(dump.width) * dump.height; ++i) {
        std::uint32_t v = 0;
        for (std::size_t b = 0; b < bytes; ++b) v |= std::uint32_t{raw[i * bytes + b]} << (8 * b);
        const guest::rgb want = unpack(v, layout);
        const guest::rgb got{dump.rgb[i * 3], dump.rgb[i * 3 + 1], dump.rgb[i * 3 + 2]};
        if (got == want) continue;
        if (differing++ == 0) {
            char text[96];
            std::snprintf(text, sizeof text, "at (%zu,%zu) %02x%02x%02x, wanted %02x%02x%02x", i % dump.width,
                          i / dump.width, got.r, got.g, got.b, want.r, want.g, want.b);
            first = text;
        }
    }
    return differing;
}

int compare_raw(const std::string& dump_path, int width, int height, const std::string& layout_text,
                const std::string& tag, const std::vector<std::string>& raws) {
    const std::string name = tag + ".screendump-equals-headless";
    guest::pixel_layout layout{};
    if (!layout_from_name(layout_text, layout)) return guest::check(false, name, "unknown layout " + layout_text), 1;
    ppm dump;
    std::string why;
    if (!read_ppm(dump_path, dump, why)) return guest::check(false, name, why), 1;
    if (dump.width != width || dump.height != height)
        return guest::check(false, name, "screen is " + std::to_string(dump.width) + "x" +
                                             std::to_string(dump.height) + ", frame " + std::to_string(width) + "x" +
                                             std::to_string(height)),
               1;
    std::string report;
    for (const std::string& raw : raws) {
        std::string first;
        const long d = raw_differences(dump, raw, layout, first);
        if (d == 0) {
            std::printf("INFO %s: the screen is headless %s\n", tag.c_str(), raw.substr(raw.rfind('/') + 1).c_str());
            return guest::check(true, name), 0;
        }
        report += (report.empty() ? "" : "; ") + raw.substr(raw.rfind('/') + 1) + ": " +
                  (d < 0 ? "unreadable" : std::to_string(d) + " pixels differ, first " + first);
    }
    return guest::check(false, name, report), 1;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string cmd = argc > 1 ? argv[1] : "";
    if (cmd == "screendump" && argc == 4) return screendump(argv[2], argv[3]);
    if (cmd == "compare" && argc == 8)
        return compare(argv[2], std::atoi(argv[3]), std::atoi(argv[4]), argv[5],
                       static_cast<unsigned>(std::strtoul(argv[6], nullptr, 10)), argv[7]);
    if (cmd == "compare-raw" && argc >= 8)
        return compare_raw(argv[2], std::atoi(argv[3]), std::atoi(argv[4]), argv[5], argv[6],
                           std::vector<std::string>(argv + 7, argv + argc));
    if (cmd == "compare-ppm" && (argc == 5 || argc == 6))
        return compare_ppm(argv[2], argv[3], argv[4], argc == 6 ? std::atoi(argv[5]) : 0);
    std::fprintf(stderr,
                 "usage: rh-screencheck screendump QMP_SOCKET OUT.ppm\n"
                 "       rh-screencheck compare DUMP.ppm WIDTH HEIGHT LAYOUT SEED TAG\n"
                 "       rh-screencheck compare-ppm DUMP.ppm EXPECTED.ppm TAG [TOLERANCE]\n"
                 "       rh-screencheck compare-raw DUMP.ppm WIDTH HEIGHT LAYOUT TAG RAW...\n");
    return 2;
}
