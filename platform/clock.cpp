// host::now_ns and host::sleep_until_ns on CLOCK_MONOTONIC.
//
// Drives: nothing. Depends on: clock_gettime, clock_nanosleep. Restores: nothing.
#include <time.h>

#include <cerrno>

#include "host/clock.h"

namespace host {

std::int64_t now_ns()
{
    timespec t{};
    clock_gettime(CLOCK_MONOTONIC, &t);
    return static_cast<std::int64_t>(t.tv_sec) * 1000000000 + t.tv_nsec;
}

void sleep_until_ns(std::int64_t deadline_ns)
{
    if (deadline_ns <= 0)
        return;
    timespec t{};
    t.tv_sec = static_cast<time_t>(deadline_ns / 1000000000);
    t.tv_nsec = static_cast<long>(deadline_ns % 1000000000);
    // An absolute deadline: restarting after EINTR neither drifts nor oversleeps.
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &t, nullptr) == EINTR) {
    }
}

}  // namespace host

namespace {

class monotonic_clock final : public host::clock {
public:
    std::int64_t now_ns() override { return host::now_ns(); }
    void sleep_until_ns(std::int64_t deadline_ns) override { host::sleep_until_ns(deadline_ns); }
};

}  // namespace

host::clock& host::system_clock()
{
    static monotonic_clock clock;
    return clock;
}
