// The monotonic clock on Linux: CLOCK_MONOTONIC in integer nanoseconds, and
// an absolute-deadline sleep (so a late wake-up does not accumulate drift).
//
// Depends on: clock_gettime, clock_nanosleep. Restores nothing on exit.
#include <cerrno>
#include <ctime>

#include "host/clock.h"

namespace platform {
namespace {

constexpr std::int64_t ns_per_s = 1000000000;

class monotonic_clock final : public host::clock {
public:
    std::int64_t now_ns() override
    {
        timespec t{};
        ::clock_gettime(CLOCK_MONOTONIC, &t);
        return static_cast<std::int64_t>(t.tv_sec) * ns_per_s + t.tv_nsec;
    }

    void sleep_until_ns(std::int64_t deadline_ns) override
    {
        timespec t{};
        t.tv_sec = static_cast<time_t>(deadline_ns / ns_per_s);
        t.tv_nsec = static_cast<long>(deadline_ns % ns_per_s);
        while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &t, nullptr) == EINTR) {
        }
    }
};

}  // namespace
}  // namespace platform

host::clock& host::system_clock()
{
    static platform::monotonic_clock clock;
    return clock;
}
