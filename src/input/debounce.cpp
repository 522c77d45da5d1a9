// Leading-edge debounce with trailing check (see debounce.h).
#include "input/debounce.h"

namespace input {

void debouncer::accept(bool level, std::int64_t t)
{
    level_ = level;
    lock_until_ = t + interval_;
    if (level)
        ++counts_.presses;
    else
        ++counts_.releases;
}

void debouncer::settle(std::int64_t t)
{
    // At most one change is pending: the raw level at the end of the lock.
    if (t >= lock_until_ && raw_ != level_) accept(raw_, lock_until_ == INT64_MIN ? t : lock_until_);
}

void debouncer::edge(std::int64_t t_ns, bool level)
{
    if (t_ns < last_) t_ns = last_;
    last_ = t_ns;
    settle(t_ns);
    raw_ = level;
    if (t_ns >= lock_until_ && raw_ != level_) accept(raw_, t_ns);
}

void debouncer::update(std::int64_t now_ns)
{
    if (now_ns < last_) now_ns = last_;
    last_ = now_ns;
    settle(now_ns);
}

debouncer::counts debouncer::take()
{
    counts c = counts_;
    counts_ = {};
    return c;
}

}  // namespace input
