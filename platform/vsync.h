// Waiting for vertical sync with a bound, and the frame timer that replaces
// it when the driver's wait errors or hangs.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <thread>

namespace platform {

// Runs a blocking "wait for the next vertical blank" call (FBIO_WAITFORVSYNC)
// on a helper thread, so the caller can give up after `timeout_ns`: some
// drivers return EBUSY, some block forever. The first error or timeout
// disables the waiter for good (the stuck thread is left behind, detached).
class vsync_waiter {
public:
    // `wait_once` blocks until a vertical blank; returns 0, or an errno value.
    vsync_waiter(std::function<int()> wait_once, std::int64_t timeout_ns);
    ~vsync_waiter();
    vsync_waiter(const vsync_waiter&) = delete;
    vsync_waiter& operator=(const vsync_waiter&) = delete;

    // Waits for the next vertical blank; false when disabled now or before.
    bool wait();
    bool enabled() const { return enabled_; }
    // Why it was disabled ("EBUSY", "no return within 100 ms"); empty while enabled.
    const std::string& reason() const { return reason_; }
    // The shortest interval between two successful waits seen so far (the
    // refresh period when the loop keeps up); 0 before two waits.
    std::int64_t measured_period_ns() const { return measured_period_ns_; }

private:
    struct shared;
    static void run(std::shared_ptr<shared> s);  // the helper thread's loop
    std::shared_ptr<shared> state_;
    std::thread thread_;  // joined on destruction unless stuck in the driver
    std::int64_t timeout_ns_;
    bool enabled_ = true;
    std::string reason_;
    std::int64_t last_ns_ = -1;
    std::int64_t measured_period_ns_ = 0;
};

// Paces frames at a fixed period on the monotonic clock.
class frame_timer {
public:
    explicit frame_timer(std::int64_t period_ns) : period_ns_(period_ns) {}
    // Sleeps until one period after the previous return (or returns at once
    // when the loop has fallen more than a period behind).
    void wait();
    std::int64_t period_ns() const { return period_ns_; }

private:
    std::int64_t period_ns_;
    std::int64_t next_ns_ = -1;
};

}  // namespace platform
