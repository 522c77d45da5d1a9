// What a program must give back to the virtual terminal it borrowed: display mode (KDGETMODE),
// keyboard mode (KDGKBMODE) and termios. Saved to a file before the program under test starts
// and compared after it ended, so a test of the game's restore path needs no code of the game.
#pragma once

#include <termios.h>

#include <string>

namespace guest {

struct vt_state {
    int display_mode = -1;   // KD_TEXT or KD_GRAPHICS
    int keyboard_mode = -1;  // K_XLATE, K_UNICODE, K_RAW, K_MEDIUMRAW or K_OFF
    termios tio{};
};

// Reads the state of the VT at tty_path; false with why on failure.
bool read_vt_state(const std::string& tty_path, vt_state& out, std::string& why);

// Makes the VT's state what `state` says; false with why on failure.
bool write_vt_state(const std::string& tty_path, const vt_state& state, std::string& why);

// "" when equal, else which parts differ.
std::string vt_difference(const vt_state& before, const vt_state& after);

bool save_vt_state(const std::string& file, const vt_state& state);
bool load_vt_state(const std::string& file, vt_state& state);

}  // namespace guest
