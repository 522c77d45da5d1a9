// The way back: everything the sinks change on the console, undone on every
// way out (normal exit, SIGINT/TERM/HUP/QUIT/PIPE, SIGSEGV/BUS/FPE/ABRT, the
// fatal path), newest change first.
//
// A sink that changes some state (termios, KD mode, keyboard mode, VT mode,
// cursor, a CRTC) saves the old value in storage of its own that outlives the
// change, then pushes an undo action. The action runs inside a signal
// handler, so it may only make async-signal-safe calls (write, ioctl,
// tcsetattr, close) and must not allocate or lock.
#pragma once

namespace platform {

using undo_fn = void (*)(void* context);

// Registers an undo action; returns a handle for drop_undo(). At most 16
// live actions (a programmer error beyond that: it aborts).
int push_undo(undo_fn fn, void* context);

// Forgets an action without running it (the sink has already put the
// state back itself on a normal close).
void drop_undo(int handle);

// Runs every registered action once, newest first, and forgets them.
// Async-signal-safe; running it twice does nothing the second time.
void run_undos();

// Installs the handlers that call run_undos() and then let the signal take
// its default course (so a parent still sees "killed by SIGSEGV"), and an
// atexit hook. Idempotent. main() calls it before opening any sink.
void install_exit_handlers();

}  // namespace platform
