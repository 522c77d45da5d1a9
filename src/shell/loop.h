// The fixed-step loop: the simulation advances in whole ticks at a fixed
// rate (default 120 per second) whatever the display does, catching up at
// most a few ticks after a stall; frames are drawn at the display's rate.
//
// All time is integer nanoseconds from a host::clock; no floating-point dt
// exists anywhere, so tick n happens at the same simulated instant on every
// machine and a replay is a plain list of per-tick commands.
#pragma once

#include <cstdint>

#include "host/clock.h"

namespace shell {

struct loop_config {
    int tick_rate = 120;         // ticks per second, 1..100000
    int max_catchup_ticks = 12;  // most ticks run for one frame; the rest are dropped
    int frame_rate = 0;          // frames per second when the display does not pace us; 0: one per tick
};

// How many ticks to run before drawing the next frame.
struct frame_plan {
    int ticks = 0;              // run this many ticks now, 0..max_catchup_ticks
    std::int64_t dropped = 0;   // ticks that fell due but are skipped (stall)
};

// Pure bookkeeping of tick deadlines. Tick deadlines are origin + k*1e9/rate
// rounded down, computed exactly: the origin moves forward one second at a
// time as ticks are consumed, so the products stay small and never overflow
// however long a kiosk runs.
class tick_scheduler {
public:
    tick_scheduler(const loop_config& config, std::int64_t start_ns);

    // Called once per frame with the current time: the ticks due since the
    // last call, capped at max_catchup_ticks (the excess is dropped, which
    // keeps the game responsive after a stall instead of fast-forwarding).
    frame_plan plan_frame(std::int64_t now_ns);

    // The time at which the next not-yet-planned tick becomes due.
    std::int64_t next_tick_ns() const;

    // Forgets any backlog: the next tick is due one period after now. For
    // resuming after a menu, a pause screen or a suspended process.
    void resync(std::int64_t now_ns);

    std::int64_t ticks_run() const { return ticks_run_; }
    std::int64_t ticks_dropped() const { return ticks_dropped_; }
    int tick_rate() const { return rate_; }

private:
    std::int64_t due_since_origin(std::int64_t now_ns) const;
    void consume(std::int64_t ticks);

    int rate_;
    int max_catchup_;
    std::int64_t origin_ns_;
    std::int64_t planned_since_origin_ = 0;  // < rate_ after each consume()
    std::int64_t ticks_run_ = 0;
    std::int64_t ticks_dropped_ = 0;
};

// One frame of the live loop: plan, run the ticks, draw, then sleep until
// the next tick (and the next frame slot, when the display does not block
// on its refresh itself). step(tick_index) runs one tick; draw() renders
// and presents. Returns the number of ticks run.
class frame_loop {
public:
    frame_loop(const loop_config& config, host::clock& clock);

    template <class Step, class Draw>
    int run_frame(Step&& step, Draw&& draw)
    {
        frame_plan plan = scheduler_.plan_frame(clock_.now_ns());
        for (int i = 0; i < plan.ticks; ++i) step(scheduler_.ticks_run() - plan.ticks + i);
        if (plan.ticks > 0 || frames_drawn_ == 0) {
            draw();
            ++frames_drawn_;
        }
        clock_.sleep_until_ns(wake_time());
        return plan.ticks;
    }

    tick_scheduler& scheduler() { return scheduler_; }
    std::int64_t frames_drawn() const { return frames_drawn_; }

private:
    std::int64_t wake_time();

    tick_scheduler scheduler_;
    host::clock& clock_;
    int frame_rate_;
    std::int64_t frame_origin_ns_;
    std::int64_t frames_drawn_ = 0;
};

}  // namespace shell
