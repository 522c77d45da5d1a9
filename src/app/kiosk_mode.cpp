// The application in kiosk mode: what the cabinet shows when nobody plays
// (the attract demos and score pages) and the service screen (see
// application.h and shell/kiosk.h).
#include "app/application.h"

namespace app {
namespace {

const char* const service_items[] = {"Back to the title", "Settings", "Quit"};

}  // namespace

bool application::kiosk_tick(const input::tick_command& c)
{
    shell::kiosk_event e = kiosk_->tick(c);
    kiosk_event(e);
    return e == shell::kiosk_event::show_title;
}

void application::kiosk_event(shell::kiosk_event e)
{
    switch (e) {
    case shell::kiosk_event::none: break;
    case shell::kiosk_event::show_title:
        demo_.reset();
        tour_.reset();
        if (in_service_) close_service();  // left alone there (kiosk.idle_timeout)
        flow_ = shell::flow(true);
        break;
    case shell::kiosk_event::start_attract:
        flow_ = shell::flow(true);
        [[fallthrough]];
    case shell::kiosk_event::next_attract: start_attract_item(); break;
    case shell::kiosk_event::abandon_game:
        game_.reset();
        game_ended_ = false;
        flow_ = shell::flow(true);
        say("kiosk: a game without input for kiosk.idle_timeout seconds was ended");
        break;
    case shell::kiosk_event::enter_service:
        in_service_ = true;
        service_cursor_ = 0;
        break;
    }
}

// Demos are the last game recorded of each kind (DATA_DIR/GAME-last.rhr);
// without one, the attract mode goes on to the next item.
void application::start_attract_item()
{
    demo_.reset();
    tour_.reset();
    shell::attract_item item = kiosk_->item();
    if (item == shell::attract_item::tour) {
        tour_ = std::make_unique<app::tour>(settings_, factory_, tick_rate_, true);
        return;
    }
    if (item == shell::attract_item::scores_ads || item == shell::attract_item::scores_ds) return;
    std::string id = item == shell::attract_item::demo_ads ? "ads" : "ds";
    std::string path = options_.data_dir + "/" + id + "-last.rhr";
    if (!options_.data_dir.empty() && available(id) && files_.exists(path)) {
        host::read_result file = files_.read(path);
        shell::decoded_replay d = shell::decode_replay(file.data, path);
        if (d.value && show_replay(*d.value, path, false, true).empty()) return;
        say(d.value ? path + ": cannot be shown" : d.error);
    }
    kiosk_event(kiosk_->demo_finished());
}

void application::service_key(shell::menu_key k)
{
    constexpr std::size_t count = std::size(service_items);
    switch (k) {
    case shell::menu_key::up: service_cursor_ = (service_cursor_ + count - 1) % count; break;
    case shell::menu_key::down: service_cursor_ = (service_cursor_ + 1) % count; break;
    case shell::menu_key::ok:
        if (service_cursor_ == 1) {
            settings_menu_ = std::make_unique<shell::settings_menu>(settings_);
            return;
        }
        if (service_cursor_ == 2) {
            quit_ = true;
            return;
        }
        [[fallthrough]];
    case shell::menu_key::back:
        close_service();
        kiosk_->leave_service();
        break;
    default: break;
    }
}

// Back to the title from the service screen: a settings menu still open
// there is closed as its back key closes it (changes saved), and a game the
// service screen interrupted is ended.
void application::close_service()
{
    in_service_ = false;
    close_settings_menu();
    game_.reset();
    game_ended_ = false;
    flow_ = shell::flow(true);
}

std::vector<std::string> service_menu_items() { return {std::begin(service_items), std::end(service_items)}; }

}  // namespace app
