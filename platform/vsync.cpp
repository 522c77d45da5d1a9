// Bounded vertical-sync waits on a helper thread; the fallback frame timer.
//
// Drives: whatever wait call it is given. Depends on: std::thread.
// Restores: nothing (a thread stuck in the driver dies with the process).
#include "vsync.h"

#include <chrono>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <thread>
#include <vector>

#include "host/clock.h"

namespace platform {

struct vsync_waiter::shared {
    std::function<int()> wait_once;
    std::mutex mutex;
    std::condition_variable cv;
    std::uint64_t requested = 0;
    std::uint64_t done = 0;
    int result = 0;
    bool stop = false;
};

void vsync_waiter::run(std::shared_ptr<shared> s)
{
    std::unique_lock<std::mutex> lock(s->mutex);
    for (;;) {
        s->cv.wait(lock, [&] { return s->stop || s->requested > s->done; });
        if (s->stop)
            return;
        lock.unlock();
        int result = s->wait_once();
        lock.lock();
        s->result = result;
        s->done = s->requested;
        s->cv.notify_all();
    }
}

vsync_waiter::vsync_waiter(std::function<int()> wait_once, std::int64_t timeout_ns)
    : state_(std::make_shared<shared>()), timeout_ns_(timeout_ns)
{
    state_->wait_once = std::move(wait_once);
    thread_ = std::thread(run, state_);
}

vsync_waiter::~vsync_waiter()
{
    {
        std::lock_guard<std::mutex> lock(state_->mutex);
        state_->stop = true;
        state_->cv.notify_all();
    }
    if (thread_.joinable())
        thread_.join();
}

bool vsync_waiter::wait()
{
    if (!enabled_)
        return false;
    std::unique_lock<std::mutex> lock(state_->mutex);
    std::uint64_t ticket = ++state_->requested;
    state_->cv.notify_all();
    bool returned = state_->cv.wait_for(lock, std::chrono::nanoseconds(timeout_ns_),
                                        [&] { return state_->done >= ticket; });
    if (!returned) {
        // The helper thread is stuck in the driver for good: let it go, and
        // keep its state referenced from here for the rest of the process
        // (never destroyed; one per sink whose driver hangs).
        static auto* abandoned = new std::vector<std::shared_ptr<shared>>;
        abandoned->push_back(state_);
        thread_.detach();
        enabled_ = false;
        reason_ = "no return within " + std::to_string(timeout_ns_ / 1'000'000) + " ms";
        return false;
    }
    if (state_->result != 0) {
        enabled_ = false;
        reason_ = std::strerror(state_->result);
        return false;
    }
    std::int64_t now = host::now_ns();
    if (last_ns_ >= 0) {
        std::int64_t interval = now - last_ns_;
        if (interval > 1'000'000 && (measured_period_ns_ == 0 || interval < measured_period_ns_))
            measured_period_ns_ = interval;
    }
    last_ns_ = now;
    return true;
}

void frame_timer::wait()
{
    std::int64_t now = host::now_ns();
    if (next_ns_ < 0 || next_ns_ + period_ns_ < now)
        next_ns_ = now;
    host::sleep_until_ns(next_ns_);
    next_ns_ += period_ns_;
}

}  // namespace platform
