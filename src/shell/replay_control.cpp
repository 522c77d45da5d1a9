// Pause, step, speed and direction of a watched replay (see replay_control.h).
#include "shell/replay_control.h"

namespace shell {

bool replay_control::pressed(const input::tick_command& c, input::action a) const
{
    return c.held(a) && (previous_ & input::bit(a)) == 0;
}

// True on the press and then, while held, every interval after the delay.
bool replay_control::repeating(const input::tick_command& c, input::action a, int& held) const
{
    if (!c.held(a)) {
        held = 0;
        return false;
    }
    ++held;
    return held == 1 || (held > delay_ && (held - delay_) % interval_ == 0);
}

std::string replay_control::speed_text() const
{
    int q = speeds[speed_];
    return q < 4 ? "1/" + std::to_string(4 / q) + "x" : std::to_string(q / 4) + "x";
}

void replay_control::tick(const input::tick_command& c, timeline& t)
{
    // Esc and a pad's B send back with pause: that stops the replay (the caller's), not this.
    bool back = c.held(input::action::menu_back);
    if (pressed(c, input::action::pause) && !back) {
        paused_ = !paused_;
        quarters_ = 0;
    }
    if (pressed(c, input::action::fire)) reverse_ = !reverse_;
    bool slower = repeating(c, input::action::rotate_left, held_back_);
    bool faster = repeating(c, input::action::rotate_right, held_forward_);
    previous_ = c.buttons;
    if (paused_) {
        if (slower) t.back();
        if (faster) t.forward();
        return;
    }
    if (slower && held_back_ == 1 && speed_ > 0) --speed_;
    if (faster && held_forward_ == 1 && speed_ + 1 < speeds.size()) ++speed_;
    for (quarters_ += speeds[speed_]; quarters_ >= 4; quarters_ -= 4)
        if (!(reverse_ ? t.back() : t.forward())) {
            quarters_ = 0;
            break;
        }
}

}  // namespace shell
