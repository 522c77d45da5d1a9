// The one fatal path: what the game calls when it cannot go on.
#pragma once

namespace host {

// Puts the console back (text mode, keyboard, termios, cursor, CRTC), prints
// "relhell: <message>" as one line on standard error and exits with
// `status`. Callable from anywhere, at any time, also before any sink is open.
[[noreturn]] void fatal(const char* message, int status = 1);

}  // namespace host
