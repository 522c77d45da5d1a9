// Hand-shake with the host around QEMU's screendump: the guest holds a picture until the host
// has taken an independent copy of the screen.
#pragma once

#include <cstdint>
#include <string>

#include "pattern.h"

namespace guest {

// Prints "SCREEN_READY tag width height layout seed end" on the console (the host watches
// the serial log for it; "end" shows the line is complete), then waits up to timeout_ms for "ACK tag" on the second serial port
// /dev/ttyS1. Returns false when no acknowledgement came (no host, or it failed).
bool announce_screen(const std::string& tag, int width, int height, const pixel_layout& layout, std::uint32_t seed,
                     int timeout_ms = 20000);

}  // namespace guest
