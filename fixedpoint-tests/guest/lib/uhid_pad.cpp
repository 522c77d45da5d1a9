#include "uhid_pad.h"

#include "hid_descriptors.h"

namespace guest {

void put_le16(bytes& b, std::size_t at, int v) {
    b[at] = static_cast<std::uint8_t>(v & 0xff);
    b[at + 1] = static_cast<std::uint8_t>((v >> 8) & 0xff);
}

// hid-sony refuses a USB DualShock 4 that does not answer feature reports 0x81 (MAC address,
// 7 bytes), 0x02 (motion sensor calibration, 37 bytes) and 0xa3 (versions, 49 bytes).
bytes ds4_feature(std::uint8_t id) {
    if (id == 0x81) return {0x81, 0x66, 0x55, 0x44, 0x33, 0x22, 0x11};
    if (id == 0xa3) {
        bytes b(49, 0);
        b[0] = 0xa3;
        put_le16(b, 35, 0x0100);  // hardware version
        put_le16(b, 41, 0x0200);  // firmware version
        return b;
    }
    if (id != 0x02) return {};
    // Calibration: gyro biases 0, +-8000 per axis at 540 deg/s, accelerometers +-8192 = +-1 g
    // (offsets 1..33, little endian); zero ranges would make the driver divide by zero.
    bytes b(37, 0);
    b[0] = 0x02;
    for (std::size_t at = 7; at <= 15; at += 4) {
        put_le16(b, at, 8000);
        put_le16(b, at + 2, -8000);
    }
    put_le16(b, 19, 540);
    put_le16(b, 21, 540);
    for (std::size_t at = 23; at <= 31; at += 4) {
        put_le16(b, at, 8192);
        put_le16(b, at + 2, -8192);
    }
    return b;
}

pad_spec dualshock4() {
    bytes r(64, 0);
    r[0] = 0x01;                       // report ID
    r[1] = 0x10;                       // LX far left
    r[2] = r[3] = r[4] = 0x80;         // other sticks centred
    r[5] = 0x08 | 0x20;                // hat centred (8) + button 2 (cross)
    // hid-sony maps cross (button 2) to BTN_SOUTH.
    return {"ds4", "Sony Interactive Entertainment Wireless Controller", 0x054c, 0x09cc,
            dualshock4_descriptor(), r, ABS_X, 0x10, BTN_SOUTH, ds4_feature};
}

pad_spec generic_pad() {
    return {"generic", "rh generic gamepad", 0x1209, 0x0001, generic_gamepad_descriptor(),
            bytes{0x01, 100, 0x9c}, ABS_Y, -100, BTN_SOUTH, nullptr};
}

bytes ds4_report(int hat, unsigned buttons, std::uint8_t lx, std::uint8_t ly) {
    bytes r(64, 0);
    r[0] = 0x01;
    r[1] = lx;
    r[2] = ly;
    r[3] = r[4] = 0x80;
    r[5] = static_cast<std::uint8_t>((hat & 0x0f) | (buttons & 0xf0));
    r[6] = static_cast<std::uint8_t>(buttons >> 8);
    return r;
}

}  // namespace guest
