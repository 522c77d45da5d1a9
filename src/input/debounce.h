// Software debounce for contacts (GPIO lines under libgpiod 1.6, which has
// no kernel debounce): zero added latency, bounce suppressed, and no press
// or release ever lost.
#pragma once

#include <cstdint>

namespace input {

// Leading-edge debounce with a trailing check. The first edge that differs
// from the debounced level is taken at once, then the line is locked for
// `interval`: edges inside the lock only update the raw level. When the lock
// ends, if the raw level differs from the debounced one, it is taken (and the
// lock starts again). So the debounced level always ends equal to the last
// raw level: a release that bounces is seen once, a tap shorter than the
// interval is a press followed by a release when the lock ends.
// Times are nanoseconds on the edge events' clock; a time earlier than the
// last one is treated as equal to it.
class debouncer {
public:
    explicit debouncer(std::int64_t interval_ns, bool initial = false) : interval_(interval_ns), raw_(initial), level_(initial) {}

    void edge(std::int64_t t_ns, bool level);
    // Settles at time now (the lock may have ended with no edge since).
    void update(std::int64_t now_ns);

    bool level() const { return level_; }
    // Presses and releases taken since the last call to take(); a tick that
    // samples the level can still see a press shorter than a tick.
    struct counts {
        int presses = 0;
        int releases = 0;
    };
    counts take();

private:
    void settle(std::int64_t t);
    void accept(bool level, std::int64_t t);

    std::int64_t interval_;
    std::int64_t lock_until_ = INT64_MIN;
    std::int64_t last_ = INT64_MIN;
    bool raw_;
    bool level_;
    counts counts_;
};

}  // namespace input
