// The fixed-step scheduler against a fake clock: exact tick counts over
// long spans, the catch-up cap, resync, and the frame loop's pacing.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "host/clock.h"
#include "shell/loop.h"

namespace {

constexpr std::int64_t second = 1000000000;

TEST(ShellLoop, RunsExactlyTheRateOverOneSecondInOddSteps)
{
    shell::tick_scheduler s({120, 1000, 0}, 5);
    std::int64_t total = 0;
    // 16.666.. ms frames are not a multiple of the 8.333.. ms tick.
    for (std::int64_t t = 5; t <= 5 + second; t += 16666667) total += s.plan_frame(t).ticks;
    total += s.plan_frame(5 + second).ticks;
    EXPECT_EQ(total, 120);
    EXPECT_EQ(s.ticks_run(), 120);
    EXPECT_EQ(s.ticks_dropped(), 0);
}

TEST(ShellLoop, TickDeadlinesAreTheRoundedUpMultiplesOfThePeriod)
{
    shell::tick_scheduler s({120, 1000, 0}, 0);
    // Tick 1 falls due at ceil(1e9/120) = 8333334 ns.
    EXPECT_EQ(s.next_tick_ns(), 8333334);
    EXPECT_EQ(s.plan_frame(8333333).ticks, 0);
    EXPECT_EQ(s.plan_frame(8333334).ticks, 1);
    EXPECT_EQ(s.next_tick_ns(), 16666667);
    EXPECT_EQ(s.plan_frame(second - 1).ticks, 118);
    EXPECT_EQ(s.plan_frame(second).ticks, 1);
    EXPECT_EQ(s.next_tick_ns(), second + 8333334);
}

TEST(ShellLoop, NoDriftOverADayOfFrames)
{
    shell::tick_scheduler s({120, 1000000, 0}, 0);
    std::int64_t total = 0;
    const std::int64_t day = 86400 * second;
    for (std::int64_t t = 0; t <= day; t += 997 * 1000000) total += s.plan_frame(t).ticks;
    total += s.plan_frame(day).ticks;
    EXPECT_EQ(total, 86400 * 120);
}

TEST(ShellLoop, HugeTimesDoNotOverflow)
{
    // A year of uptime before the loop starts, then one second.
    const std::int64_t year = 365LL * 86400 * second;
    shell::tick_scheduler s({1000, 100000, 0}, year);
    std::int64_t total = 0;
    for (int i = 1; i <= 10; ++i) total += s.plan_frame(year + i * second / 10).ticks;
    EXPECT_EQ(total, 1000);
}

TEST(ShellLoop, CatchUpIsCappedAndTheBacklogDropped)
{
    shell::tick_scheduler s({120, 5, 0}, 0);
    shell::frame_plan p = s.plan_frame(second);  // a one-second stall
    EXPECT_EQ(p.ticks, 5);
    EXPECT_EQ(p.dropped, 115);
    // Afterwards the loop runs at the normal rate again, not fast-forwarding.
    EXPECT_EQ(s.plan_frame(second + 8333334).ticks, 1);
    EXPECT_EQ(s.ticks_run(), 6);
    EXPECT_EQ(s.ticks_dropped(), 115);
}

TEST(ShellLoop, ResyncForgetsTheBacklog)
{
    shell::tick_scheduler s({60, 100, 0}, 0);
    s.resync(10 * second);
    EXPECT_EQ(s.plan_frame(10 * second).ticks, 0);
    EXPECT_EQ(s.plan_frame(10 * second + second / 2).ticks, 30);
}

TEST(ShellLoop, ClockGoingBackwardsRunsNothing)
{
    shell::tick_scheduler s({120, 10, 0}, second);
    EXPECT_EQ(s.plan_frame(0).ticks, 0);
    EXPECT_EQ(s.plan_frame(second + second / 120 + 1).ticks, 1);
}

TEST(ShellLoop, FrameLoopSleepsToTheNextTickAndNumbersTicksInOrder)
{
    host::fake_clock clock(0);
    shell::frame_loop loop({120, 4, 0}, clock);
    std::vector<std::int64_t> ticks;
    int draws = 0;
    for (int i = 0; i < 241; ++i)
        loop.run_frame([&](std::int64_t t) { ticks.push_back(t); }, [&] { ++draws; });
    // The fake clock jumps to each deadline, so every frame runs one tick
    // (the first frame, at time 0, runs none but still draws).
    ASSERT_EQ(ticks.size(), 240u);
    for (std::size_t i = 0; i < ticks.size(); ++i) EXPECT_EQ(ticks[i], static_cast<std::int64_t>(i));
    EXPECT_EQ(draws, 241);
    EXPECT_EQ(clock.now_ns(), 2 * second + 8333334);  // asleep until tick 241
}

TEST(ShellLoop, FrameRateLimitsDrawingBelowTheTickRate)
{
    host::fake_clock clock(0);
    shell::frame_loop loop({120, 12, 30}, clock);
    std::int64_t ticks = 0;
    while (clock.now_ns() <= second) loop.run_frame([&](std::int64_t) { ++ticks; }, [] {});
    // 30 frames per second, each running the 4 ticks due since the last.
    EXPECT_EQ(loop.frames_drawn(), 31);
    EXPECT_EQ(ticks, 120);
}

}  // namespace
