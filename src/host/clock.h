// The monotonic clock the game loop paces itself by: integer nanoseconds,
// never wall-clock time and never a floating-point duration.
//
// The simulation never reads the clock; the loop does, to decide how many
// fixed ticks to run and when to show a frame.
#pragma once

#include <cstdint>

namespace host {

// Nanoseconds since an arbitrary fixed start (CLOCK_MONOTONIC on Linux);
// never goes backwards, unaffected by changes of the wall clock.
std::int64_t now_ns();

// Returns at or after the monotonic time `deadline_ns` (at once if it has
// passed). Signals do not cut the wait short.
void sleep_until_ns(std::int64_t deadline_ns);

// A source of monotonic time as an object, so the loop (src/shell/loop.h)
// can be driven by fake_clock in tests. The loop calls now_ns() once per
// displayed frame and sleep_until_ns() when it is ahead of both the next
// tick and the next frame.
class clock {
public:
    virtual ~clock() = default;
    virtual std::int64_t now_ns() = 0;
    virtual void sleep_until_ns(std::int64_t deadline_ns) = 0;
};

// The machine's clock: host::now_ns and host::sleep_until_ns as a clock.
clock& system_clock();

// A clock that moves only when told to: sleeping jumps to the deadline, so a
// test of the loop runs in no real time at all.
class fake_clock final : public clock {
public:
    explicit fake_clock(std::int64_t start_ns = 0) : now_(start_ns) {}
    std::int64_t now_ns() override { return now_; }
    void sleep_until_ns(std::int64_t deadline_ns) override
    {
        if (deadline_ns > now_) now_ = deadline_ns;
    }
    void advance(std::int64_t ns) { now_ += ns; }

private:
    std::int64_t now_;
};

}  // namespace host
