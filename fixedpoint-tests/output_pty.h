// Test helpers for the terminal sink: a pseudo-terminal whose master side
// is read in the background, and a decoder that turns the escape sequences
// the sink wrote back into pixels.
#pragma once

#include <pty.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace output_test {

class pty_pair {
public:
    pty_pair(int cols, int rows)
    {
        winsize ws{};
        ws.ws_col = static_cast<unsigned short>(cols);
        ws.ws_row = static_cast<unsigned short>(rows);
        ok = openpty(&master, &slave, nullptr, nullptr, &ws) == 0;
    }
    ~pty_pair()
    {
        stop_reading();
        if (ok) {
            close(master);
            close(slave);
        }
    }
    void resize(int cols, int rows) const
    {
        winsize ws{};
        ws.ws_col = static_cast<unsigned short>(cols);
        ws.ws_row = static_cast<unsigned short>(rows);
        ioctl(master, TIOCSWINSZ, &ws);
    }
    void start_reading()
    {
        running = true;
        reader = std::thread([this] {
            char buf[4096];
            while (running) {
                if (held) {
                    std::this_thread::sleep_for(std::chrono::milliseconds(1));
                    continue;
                }
                pollfd p{master, POLLIN, 0};
                if (poll(&p, 1, 10) <= 0)
                    continue;
                ssize_t n = read(master, buf, sizeof buf);
                if (n <= 0)
                    break;
                std::lock_guard<std::mutex> lock(mutex);
                data.append(buf, static_cast<std::size_t>(n));
            }
        });
    }
    void stop_reading()
    {
        running = false;
        if (reader.joinable())
            reader.join();
    }
    // Everything written on the terminal side before this call. A marker is
    // written after it on the same side, and everything before the marker is
    // returned: no quiet period is guessed, so a reader held up on a loaded
    // machine only makes this wait longer (at most 60 s, for a broken test).
    std::string take()
    {
        static constexpr char marker[] = "\x1b]relhell-test-mark\x07";
        std::string out;
        if (!running || !write_all(slave, marker, sizeof marker - 1))
            return out;
        for (int i = 0; i < 60000; ++i) {
            {
                std::lock_guard<std::mutex> lock(mutex);
                if (std::size_t at = data.find(marker); at != std::string::npos) {
                    out = data.substr(0, at);
                    data.erase(0, at + sizeof marker - 1);
                    return out;
                }
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        std::lock_guard<std::mutex> lock(mutex);
        out.swap(data);
        return out;
    }
    // While held, the reader reads nothing (a stand-in for a starved thread).
    void hold_reader(bool on) { held = on; }

    bool ok = false;
    int master = -1;
    int slave = -1;

private:
    static bool write_all(int fd, const char* p, std::size_t n)
    {
        while (n > 0) {
            ssize_t w = write(fd, p, n);
            if (w < 0 && errno == EINTR)
                continue;
            if (w <= 0)
                return false;
            p += w;
            n -= static_cast<std::size_t>(w);
        }
        return true;
    }

    std::atomic<bool> running{false};
    std::atomic<bool> held{false};
    std::thread reader;
    std::mutex mutex;
    std::string data;
};

// A minimal terminal: cursor moves (CUP), SGR colours (0, 38/48 with ;2;r;g;b
// or ;5;n), the glyphs space, upper half, lower half, full block. Every cell
// holds the pixel colours it shows: top and bottom.
struct decoded_screen {
    int cols = 0, rows = 0;
    std::vector<std::uint32_t> pixels;  // cols x 2*rows; ~0 never written
    int glyphs = 0;                     // cells written by the last feed()
    int unknown = 0;                    // sequences or bytes this decoder does not know
    std::uint32_t (*palette)(std::uint8_t) = nullptr;

    decoded_screen(int c, int r) : cols(c), rows(r), pixels(static_cast<std::size_t>(c) * 2 * r, ~0u) {}

    std::uint32_t pixel(int x, int y) const { return pixels[static_cast<std::size_t>(y) * cols + x]; }

    void feed(const std::string& s)
    {
        glyphs = 0;
        for (std::size_t i = 0; i < s.size();) {
            unsigned char c = static_cast<unsigned char>(s[i]);
            if (c == 0x1b && i + 1 < s.size() && s[i + 1] == '[') {
                std::size_t k = i + 2;
                while (k < s.size() && (static_cast<unsigned char>(s[k]) < 0x40 || s[k] > 0x7e))
                    ++k;
                if (k >= s.size())
                    break;
                csi(s.substr(i + 2, k - i - 2), s[k]);
                i = k + 1;
            } else if (s.compare(i, 3, "\xe2\x96\x80") == 0) {
                put(fg, bg), i += 3;
            } else if (s.compare(i, 3, "\xe2\x96\x84") == 0) {
                put(bg, fg), i += 3;
            } else if (s.compare(i, 3, "\xe2\x96\x88") == 0) {
                put(fg, fg), i += 3;
            } else if (c == ' ') {
                put(bg, bg), ++i;
            } else {
                ++unknown, ++i;
            }
        }
    }

private:
    int row = 0, col = 0;
    std::uint32_t fg = ~0u, bg = ~0u;

    void put(std::uint32_t top, std::uint32_t bottom)
    {
        if (row >= 0 && row < rows && col >= 0 && col < cols) {
            pixels[static_cast<std::size_t>(2 * row) * cols + col] = top;
            pixels[static_cast<std::size_t>(2 * row + 1) * cols + col] = bottom;
        } else {
            ++unknown;
        }
        ++glyphs;
        if (col < cols - 1)
            ++col;
    }

    static std::vector<int> numbers(const std::string& p)
    {
        std::vector<int> v{0};
        for (char ch : p) {
            if (ch == ';')
                v.push_back(0);
            else if (ch >= '0' && ch <= '9')
                v.back() = v.back() * 10 + (ch - '0');
        }
        return v;
    }

    void csi(const std::string& params, char final)
    {
        if (final == 'H') {
            std::vector<int> n = numbers(params);
            row = (n.size() > 0 && n[0] > 0 ? n[0] : 1) - 1;
            col = (n.size() > 1 && n[1] > 0 ? n[1] : 1) - 1;
        } else if (final == 'm') {
            std::vector<int> n = numbers(params);
            for (std::size_t k = 0; k < n.size(); ++k) {
                if (n[k] == 0) {
                    fg = bg = ~0u;
                } else if ((n[k] == 38 || n[k] == 48) && k + 4 < n.size() + 0 && n[k + 1] == 2) {
                    std::uint32_t v = static_cast<std::uint32_t>(n[k + 2] << 16 | n[k + 3] << 8 | n[k + 4]);
                    (n[k] == 38 ? fg : bg) = v;
                    k += 4;
                } else if ((n[k] == 38 || n[k] == 48) && k + 2 < n.size() && n[k + 1] == 5 && palette) {
                    (n[k] == 38 ? fg : bg) = palette(static_cast<std::uint8_t>(n[k + 2]));
                    k += 2;
                } else {
                    ++unknown;
                }
            }
        } else if (params.starts_with("?") || params.starts_with(">") || params.starts_with("<") || final == 'J') {
            // modes (alternate screen, cursor, wrap, sync), keyboard protocol, clear
        } else {
            ++unknown;
        }
    }
};

}  // namespace output_test
