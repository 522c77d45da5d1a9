// Edge detection and auto-repeat of the menu keys (see menu_input.h).
#include "shell/menu_input.h"

namespace shell {
namespace {

using input::action;

// ok and back do not repeat: holding fire must not run through a menu.
constexpr action key_actions[6] = {action::menu_up, action::menu_down, action::menu_left,
                                   action::menu_right, action::menu_ok, action::menu_back};
constexpr bool repeats[6] = {true, true, true, true, false, false};

}  // namespace

std::vector<menu_key> menu_input::keys(const input::tick_command& command)
{
    std::vector<menu_key> fired;
    for (int k = 0; k < 6; ++k) {
        if (!command.held(key_actions[k])) {
            held_[k] = 0;
            continue;
        }
        int t = held_[k]++;
        bool repeat = repeats[k] && t >= delay_ && (t - delay_) % interval_ == 0;
        if (t == 0 || repeat) fired.push_back(static_cast<menu_key>(k));
    }
    return fired;
}

}  // namespace shell
