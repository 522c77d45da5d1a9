// What the shell needs of a game (the AdS and dS games implement it): a
// step function over plain state, its hash, and its trace record. The
// shell owns everything around it: settings, seed, input, the loop,
// recording and checking replays, traces.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>

#include "input/actions.h"
#include "shell/settings.h"
#include "shell/trace.h"

namespace shell {

// The colour every frame starts from: the shell clears the canvas to it before a game draws
// (or the screen's last copy of the previous frame left it so, host::frame_sink::
// present_and_clear), so a game drawn over it needs no clear of its own.
inline constexpr std::uint32_t frame_background = 0x0b0d1a;

class game {
public:
    virtual ~game() = default;
    // "ads" or "ds": the settings prefix, the replay's and the trace's game id.
    virtual std::string_view id() const = 0;
    // Starts a new game. Everything the simulation does afterwards must be
    // a function of (the gameplay settings, seed, commands) alone.
    virtual void reset(const settings& s, std::uint64_t seed) = 0;
    // Advances one tick with the command of that tick.
    virtual void step(const input::tick_command& command) = 0;
    // Hash of the whole simulated state (state_hash.h), gameplay random
    // stream included, cosmetic state excluded.
    virtual std::uint64_t state_hash() const = 0;
    // Fills every field of `r` except tick.
    virtual void trace(trace_record& r) const = 0;
    virtual bool over() const = 0;

    // A copy of the whole game (simulation and view state), for rewinding
    // a replay: periodic snapshots, re-simulated from the nearest earlier
    // one (shell/timeline.h). Null when the game cannot be copied; then a
    // rewind re-simulates from the start.
    virtual std::unique_ptr<game> clone() const { return nullptr; }
    // About how many bytes a clone holds, for the snapshots' memory cap.
    virtual std::size_t footprint() const { return 0; }
};

}  // namespace shell
