// The kiosk supervisor's transitions (see kiosk.h).
#include "shell/kiosk.h"

#include <cstdlib>

namespace shell {
namespace {

constexpr int max_credits = 99;
// Stick deflections below this do not count as a player (worn sticks drift).
constexpr int stick_deadzone = 8192;

constexpr std::uint32_t service_combination = input::bit(input::action::start) | input::bit(input::action::menu_back);

std::int64_t seconds_to_ticks(const settings& s, const char* key, std::int64_t fallback, int tick_rate)
{
    return s.find(key) ? static_cast<std::int64_t>(s.real(key) * tick_rate) : fallback * tick_rate;
}

}  // namespace

kiosk_config kiosk_config_from(const settings& s, int tick_rate)
{
    kiosk_config c;
    c.attract_after = seconds_to_ticks(s, "kiosk.attract_after", 60, tick_rate);
    c.idle_timeout = seconds_to_ticks(s, "kiosk.idle_timeout", 90, tick_rate);
    c.scores_page = seconds_to_ticks(s, "kiosk.scores_page", 10, tick_rate);
    c.demo_limit = 120 * static_cast<std::int64_t>(tick_rate);
    c.service_hold = 3 * static_cast<std::int64_t>(tick_rate);
    c.credits_required = s.find("kiosk.credits") && s.flag("kiosk.credits");
    c.tour = s.find("kiosk.attract_tour") && s.flag("kiosk.attract_tour");
    c.tour_limit = 300 * static_cast<std::int64_t>(tick_rate);
    return c;
}

bool kiosk::active(const input::tick_command& c)
{
    return c.buttons != 0 || std::abs(c.stick_x) >= stick_deadzone || std::abs(c.stick_y) >= stick_deadzone;
}

kiosk_event kiosk::next_item()
{
    item_ = static_cast<attract_item>((static_cast<int>(item_) + 1) % (config_.tour ? 5 : 4));
    item_ticks_ = 0;
    return kiosk_event::next_attract;
}

// Holding the combination for service_hold ticks opens the service screen
// from anywhere; it must be released and held again to open it once more.
kiosk_event kiosk::update_service(const input::tick_command& c)
{
    held_ = (c.buttons & service_combination) == service_combination ? held_ + 1 : 0;
    if (held_ != config_.service_hold || screen_ == kiosk_screen::service) return kiosk_event::none;
    screen_ = kiosk_screen::service;
    return kiosk_event::enter_service;
}

kiosk_event kiosk::tick(const input::tick_command& c)
{
    bool coin = (c.buttons & ~previous_buttons_ & input::bit(input::action::coin)) != 0;
    previous_buttons_ = c.buttons;
    if (coin && credits_ < max_credits) ++credits_;
    if (kiosk_event e = update_service(c); e != kiosk_event::none) return e;

    idle_ = active(c) ? 0 : idle_ + 1;
    switch (screen_) {
    case kiosk_screen::title:
        if (idle_ < config_.attract_after) return kiosk_event::none;
        screen_ = kiosk_screen::attract;
        item_ = attract_item::demo_ads;
        item_ticks_ = 0;
        return kiosk_event::start_attract;
    case kiosk_screen::attract:
        if (idle_ == 0) {
            screen_ = kiosk_screen::title;
            return kiosk_event::show_title;
        }
        ++item_ticks_;
        if (item_ == attract_item::scores_ads || item_ == attract_item::scores_ds)
            return item_ticks_ >= config_.scores_page ? next_item() : kiosk_event::none;
        return item_ticks_ >= (item_ == attract_item::tour ? config_.tour_limit : config_.demo_limit) ? next_item()
                                                                                                 : kiosk_event::none;
    case kiosk_screen::playing:
        if (idle_ < config_.idle_timeout) return kiosk_event::none;
        screen_ = kiosk_screen::title;
        idle_ = 0;
        return kiosk_event::abandon_game;
    case kiosk_screen::service:
        // A cabinet left on the service screen (or in its settings) must
        // not stay there: after the game's idle timeout the title returns.
        if (idle_ < config_.idle_timeout) return kiosk_event::none;
        screen_ = kiosk_screen::title;
        idle_ = 0;
        return kiosk_event::show_title;
    }
    return kiosk_event::none;
}

bool kiosk::start_game()
{
    if (screen_ != kiosk_screen::title) return false;
    if (config_.credits_required) {
        if (credits_ == 0) return false;
        --credits_;
    }
    screen_ = kiosk_screen::playing;
    idle_ = 0;
    return true;
}

void kiosk::game_finished()
{
    if (screen_ == kiosk_screen::playing) screen_ = kiosk_screen::title;
    idle_ = 0;
}

kiosk_event kiosk::demo_finished()
{
    if (screen_ != kiosk_screen::attract ||
        (item_ != attract_item::demo_ads && item_ != attract_item::demo_ds && item_ != attract_item::tour))
        return kiosk_event::none;
    return next_item();
}

void kiosk::leave_service()
{
    if (screen_ != kiosk_screen::service) return;
    screen_ = kiosk_screen::title;
    idle_ = 0;
}

}  // namespace shell
