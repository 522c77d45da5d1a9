// The monotonic clock the game loop paces itself by: integer nanoseconds,
// never wall-clock time and never a floating-point duration.
#pragma once

#include <cstdint>

namespace host {

// A source of monotonic time. The loop (src/shell/loop.h) calls now_ns()
// once per displayed frame and sleep_until_ns() when it is ahead of both the
// next tick and the next frame; tests drive the loop with fake_clock.
class clock {
public:
    virtual ~clock() = default;
    // Nanoseconds since an arbitrary fixed origin; never decreases.
    virtual std::int64_t now_ns() = 0;
    // Returns at or after `deadline_ns` (immediately when it has passed).
    virtual void sleep_until_ns(std::int64_t deadline_ns) = 0;
};

// The machine's CLOCK_MONOTONIC; implemented in platform/shell_clock.cpp.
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
