// A replay as a timeline one can move along: forwards tick by tick (every
// hash point checked, stopping at the first that differs), backwards, or
// to any tick. Going back restores the nearest earlier snapshot of the game
// and re-simulates from it; the simulation being a pure function of
// (settings, seed, commands), the state reached is the one played.
//
// Snapshots (game::clone) are taken every `snapshot_every` ticks as the
// timeline first passes them. When their bytes (game::footprint) pass the
// memory cap, every other one is dropped and the interval doubles, so an
// hour-long replay stays within the cap at the price of longer
// re-simulations. Stepping back repeatedly inside one interval re-uses a
// second, finer set of snapshots made while re-simulating that interval,
// so reverse play costs a few ticks of simulation per tick shown.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "input/actions.h"
#include "shell/game.h"
#include "shell/replay.h"

namespace shell {

struct timeline_config {
    std::int64_t snapshot_every = 240;       // ticks between snapshots (2 s at 120 ticks/s), at least 1
    std::size_t memory_cap = 16u << 20;      // bytes of snapshots kept; 0: none (re-simulate from the start)
    std::int64_t fine_snapshots = 16;        // snapshots made in an interval while stepping back in it
};

class timeline {
public:
    // `start` makes the game as it is before the replay's first tick (reset
    // with the recorded settings and seed). `r` must outlive the timeline.
    timeline(const replay& r, std::function<std::unique_ptr<game>()> start, timeline_config config = {});

    std::int64_t tick() const { return tick_; }
    std::int64_t end() const { return static_cast<std::int64_t>(replay_.ticks); }
    const game& current() const { return *game_; }
    // The first hash point whose state differed (forward() refuses to pass it).
    const std::optional<replay_mismatch>& mismatch() const { return mismatch_; }
    // The recorded command of tick t (0 <= t < end()).
    input::tick_command command_at(std::int64_t t) const;

    // One tick forward; false at the end or at a divergence.
    bool forward();
    // One tick back; false at tick 0.
    bool back();
    // To tick t (clamped to 0..end(), and to the divergence when there is one).
    void seek(std::int64_t t);
    // To tick t with `state` as the game there (a copy of the game that
    // played the replay, e.g. one paused now), without re-simulating; null:
    // seek(t).
    void adopt(std::int64_t t, std::unique_ptr<game> state);

    std::size_t snapshot_count() const { return coarse_.size(); }
    std::size_t snapshot_bytes() const { return coarse_bytes_; }
    std::int64_t snapshot_interval() const { return interval_; }
    // Ticks simulated so far (forward steps and re-simulations), for tests and figures.
    std::int64_t ticks_simulated() const { return simulated_; }

private:
    struct snapshot {
        std::int64_t tick;
        std::unique_ptr<game> state;
        std::size_t bytes;
    };

    void step_game();  // game_ one tick on, hash checked
    void keep_snapshot();
    void thin_out();
    void restore_at_or_before(std::int64_t t);
    std::int64_t fine_every() const;

    const replay& replay_;
    std::function<std::unique_ptr<game>()> start_;
    timeline_config config_;
    std::vector<std::int64_t> run_ends_;  // tick after each run of replay_.runs
    std::unique_ptr<game> game_;
    std::int64_t tick_ = 0;
    std::optional<replay_mismatch> mismatch_;
    bool clonable_ = true;

    std::int64_t interval_;
    std::vector<snapshot> coarse_;  // increasing ticks, multiples of interval_
    std::size_t coarse_bytes_ = 0;
    std::vector<snapshot> fine_;    // inside [fine_base_, fine_base_ + interval_)
    std::int64_t fine_base_ = -1;
    std::int64_t simulated_ = 0;
};

}  // namespace shell
