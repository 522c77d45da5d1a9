// Tick deadlines in exact integer arithmetic (see loop.h).
#include "shell/loop.h"

#include <algorithm>
#include <cassert>

namespace shell {
namespace {

constexpr std::int64_t ns_per_s = 1000000000;

// floor(elapsed * rate / 1e9) without forming the (possibly overflowing)
// product: whole seconds and the remainder are scaled separately.
std::int64_t ticks_in(std::int64_t elapsed_ns, int rate)
{
    if (elapsed_ns <= 0) return 0;
    return elapsed_ns / ns_per_s * rate + elapsed_ns % ns_per_s * rate / ns_per_s;
}

// The first instant at which `ticks` ticks have fallen due: ceil(ticks*1e9/rate).
std::int64_t instant_of(std::int64_t ticks, int rate)
{
    return (ticks * ns_per_s + rate - 1) / rate;
}

}  // namespace

tick_scheduler::tick_scheduler(const loop_config& config, std::int64_t start_ns)
    : rate_(std::clamp(config.tick_rate, 1, 100000)),
      max_catchup_(std::max(1, config.max_catchup_ticks)),
      origin_ns_(start_ns)
{
}

std::int64_t tick_scheduler::due_since_origin(std::int64_t now_ns) const
{
    return ticks_in(now_ns - origin_ns_, rate_);
}

void tick_scheduler::consume(std::int64_t ticks)
{
    planned_since_origin_ += ticks;
    std::int64_t seconds = planned_since_origin_ / rate_;
    origin_ns_ += seconds * ns_per_s;
    planned_since_origin_ -= seconds * rate_;
}

frame_plan tick_scheduler::plan_frame(std::int64_t now_ns)
{
    frame_plan plan;
    std::int64_t backlog = due_since_origin(now_ns) - planned_since_origin_;
    if (backlog <= 0) return plan;
    plan.ticks = static_cast<int>(std::min<std::int64_t>(backlog, max_catchup_));
    plan.dropped = backlog - plan.ticks;
    ticks_run_ += plan.ticks;
    ticks_dropped_ += plan.dropped;
    consume(backlog);
    return plan;
}

std::int64_t tick_scheduler::next_tick_ns() const
{
    return origin_ns_ + instant_of(planned_since_origin_ + 1, rate_);
}

void tick_scheduler::resync(std::int64_t now_ns)
{
    origin_ns_ = now_ns;
    planned_since_origin_ = 0;
}

frame_loop::frame_loop(const loop_config& config, host::clock& clock)
    : scheduler_(config, clock.now_ns()),
      clock_(clock),
      frame_rate_(std::max(0, config.frame_rate)),
      frame_origin_ns_(clock.now_ns())
{
}

// Frame slots are origin + k*1e9/frame_rate; the next slot after "now" is
// found by counting whole slots, the same exact arithmetic as the ticks.
std::int64_t frame_loop::wake_time()
{
    std::int64_t next = scheduler_.next_tick_ns();
    if (frame_rate_ == 0) return next;
    std::int64_t now = clock_.now_ns();
    std::int64_t slots = ticks_in(now - frame_origin_ns_, frame_rate_) + 1;
    std::int64_t seconds = slots / frame_rate_;
    frame_origin_ns_ += seconds * ns_per_s;
    slots -= seconds * frame_rate_;
    assert(slots >= 0);
    return std::max(next, frame_origin_ns_ + instant_of(slots, frame_rate_));
}

}  // namespace shell
