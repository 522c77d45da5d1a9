// The virtual terminal around a graphics test: fbcon draws its text and cursor on fb0 unless
// the VT is in KD_GRAPHICS, so every picture test holds the VT in graphics mode.
#pragma once

#include <string>

namespace guest {

constexpr const char* test_vt = "/dev/tty1";

// KDGETMODE of the VT open at fd: KD_TEXT or KD_GRAPHICS, or -1 on error.
int vt_mode(int fd);

// Puts test_vt in KD_GRAPHICS for its lifetime and back into KD_TEXT at the end.
class graphics_mode {
public:
    graphics_mode();
    ~graphics_mode();
    graphics_mode(const graphics_mode&) = delete;
    graphics_mode& operator=(const graphics_mode&) = delete;

    // True when the VT reported KD_GRAPHICS after the switch.
    bool active() const { return active_; }
    // Why it is not active, for the failure line.
    const std::string& error() const { return error_; }

private:
    int fd_ = -1;
    bool active_ = false;
    std::string error_;
};

}  // namespace guest
