// The application's ticks: menus, the running game and its recording, the
// kiosk and its attract demos, replays on screen (see application.h).
#include "app/application.h"

#include <algorithm>

#include "shell/config.h"
#include "shell/drawable.h"

namespace app {

namespace {

constexpr int notice_seconds = 3;

bool pressed(const input::tick_command& c, std::uint32_t previous, input::action a)
{
    return c.held(a) && (previous & input::bit(a)) == 0;
}

bool has(const std::vector<shell::menu_key>& keys, shell::menu_key k)
{
    return std::find(keys.begin(), keys.end(), k) != keys.end();
}

// The game a choice-menu item starts (the flow's items name the spacetime).
std::string game_of_item(std::string_view item) { return item.starts_with("Anti-de Sitter") ? "ads" : "ds"; }

int tick_rate_of(const shell::settings& s)
{
    return s.find("game.tick_rate") ? static_cast<int>(s.integer("game.tick_rate")) : 120;
}

}  // namespace

application::application(shell::settings& s, host::file_store& files, shell::game_factory factory, app_options options)
    : settings_(s), files_(files), factory_(std::move(factory)), options_(std::move(options)),
      tick_rate_(tick_rate_of(s)), flow_(options_.kiosk),
      // A terminal holds a tapped key for 0.6 s; the repeat starts after it.
      menu_keys_(tick_rate_ * 7 / 10, std::max(1, tick_rate_ / 12))
{
    if (options_.kiosk) kiosk_.emplace(shell::kiosk_config_from(s, tick_rate_));
    for (const std::string& id : options_.games) {
        if (options_.data_dir.empty()) {
            tables_.emplace_back(id);
            continue;
        }
        shell::loaded_scores loaded = shell::load_scores(files_, options_.data_dir, id);
        if (!loaded.message.empty()) say(loaded.message);
        tables_.push_back(std::move(loaded.table));
    }
}

application::~application() = default;

std::vector<std::string> application::take_messages()
{
    std::vector<std::string> out;
    out.swap(messages_);
    return out;
}

bool application::available(std::string_view id) const
{
    return std::find(options_.games.begin(), options_.games.end(), id) != options_.games.end();
}

const shell::score_table& application::scores(std::string_view game) const
{
    static const shell::score_table none;
    for (const auto& t : tables_)
        if (t.game() == game) return t;
    return none;
}

view application::current_view() const
{
    if (in_service_) return view::service;
    if (demo_) return view::demo;
    if (tour_) return view::tour;
    if (flow_.current() == shell::screen::playing && game_) return view::playing;
    return view::menu;
}

void application::tick(const input::tick_command& c, std::string_view hold_notice)
{
    hold_notice_ = hold_notice;
    if (notice_ticks_ > 0 && --notice_ticks_ == 0) notice_.clear();
    if (!hold_notice_.empty()) {  // a pad is missing: nothing moves until it is back
        previous_buttons_ = c.buttons;
        return;
    }
    std::vector<shell::menu_key> keys = menu_keys_.keys(c);
    if (!kiosk_ && c.held(input::action::quit)) {
        quit_ = true;
        return;
    }
    if (kiosk_ && kiosk_tick(c)) {
        previous_buttons_ = c.buttons;
        return;
    }
    if (in_service_) {
        if (settings_menu_) menu_tick(c, keys);
        else
            for (shell::menu_key k : keys) service_key(k);
    } else if (demo_) {
        if (!demo_->attract && has(keys, shell::menu_key::back)) {
            stop_watching();
        } else if (!demo_->attract || kiosk_->screen() == shell::kiosk_screen::attract) {
            demo_tick(c);
        }
    } else if (tour_) {
        tour_->tick(keys);
        if (tour_->done()) {
            tour_.reset();
            if (kiosk_ && kiosk_->screen() == shell::kiosk_screen::attract) kiosk_event(kiosk_->demo_finished());
            else flow_.tour_closed();
        }
    } else if (kiosk_ && kiosk_->screen() == shell::kiosk_screen::attract) {
        // a high-score page of the attract mode: input only ends it (kiosk_tick)
    } else if (flow_.current() == shell::screen::playing && game_) {
        play_tick(c, keys);
    } else {
        menu_tick(c, keys);
    }
    if (kiosk_ && game_ended_ && flow_.current() != shell::screen::game_over &&
        flow_.current() != shell::screen::name_entry) {
        kiosk_->game_finished();
        game_ended_ = false;
    }
    previous_buttons_ = c.buttons;
}

void application::play_tick(const input::tick_command& c, const std::vector<shell::menu_key>& keys)
{
    if (pressed(c, previous_buttons_, input::action::pause) || has(keys, shell::menu_key::back)) {
        flow_.open_pause_menu();
        return;
    }
    game_->step(c);
    ++game_ticks_;
    recorder_->record(c);
    if (recorder_->hash_due()) recorder_->record_hash(game_->state_hash());
    if (game_->over()) finish_game({});
}

// The paused camera: `view` in the pause menu hands the controls to the game's camera (a
// drawable's camera_tick) until pause or back, which bring the menu back.
bool application::camera_tick(const input::tick_command& c, const std::vector<shell::menu_key>& keys)
{
    auto* d = dynamic_cast<shell::drawable*>(game_.get());
    if (!d) return false;
    if (!camera_) {
        camera_ = pressed(c, previous_buttons_, input::action::view);
        return camera_;
    }
    if (pressed(c, previous_buttons_, input::action::pause) || has(keys, shell::menu_key::back)) {
        camera_ = false;
        d->camera_end();
        return true;
    }
    d->camera_tick(c);
    return true;
}

// The settings menu edits the settings in place; closing it keeps what was
// changed in the configuration file too.
void application::close_settings_menu()
{
    if (settings_menu_ && settings_menu_->dirty() && !options_.config_file.empty()) {
        std::string e = shell::save_config(files_, options_.config_file, settings_);
        say(e.empty() ? "settings saved to " + options_.config_file : e);
    }
    settings_menu_.reset();
}

void application::menu_tick(const input::tick_command& c, const std::vector<shell::menu_key>& keys)
{
    if (settings_menu_) {
        for (shell::menu_key k : keys) {
            settings_menu_->press(k);
            if (!settings_menu_->done()) continue;
            close_settings_menu();
            flow_.settings_closed();
            break;
        }
        return;
    }
    if (picker_) {
        for (shell::menu_key k : keys) {
            picker_->press(k);
            if (picker_->done()) {
                name_done();
                break;
            }
        }
        return;
    }
    if (flow_.current() == shell::screen::pause_menu && camera_tick(c, keys)) return;
    if (flow_.current() == shell::screen::pause_menu && pressed(c, previous_buttons_, input::action::pause)) {
        handle(flow_.press(shell::menu_key::back));
        return;
    }
    for (shell::menu_key k : keys) {
        press_menu(k);
        if (settings_menu_ || picker_ || current_view() != view::menu) break;
    }
}

// The flow's menus, with what the flow cannot know: which games exist,
// and whether the kiosk has a credit.
void application::press_menu(shell::menu_key k)
{
    bool any_game = !options_.games.empty();
    if (flow_.current() == shell::screen::title && k == shell::menu_key::ok && flow_.items()[flow_.cursor()] == "Play" &&
        !any_game) {
        notice_ = "No game is built into this program";
        notice_ticks_ = notice_seconds * tick_rate_;
        return;
    }
    shell::flow_event e = flow_.press(k);
    if (flow_.current() == shell::screen::choose_game && available(options_.only_game)) {
        for (std::size_t n = 0; n < flow_.items().size() && game_of_item(flow_.items()[flow_.cursor()]) != options_.only_game; ++n)
            flow_.press(shell::menu_key::down);
        e = flow_.press(shell::menu_key::ok);
    } else if (flow_.current() == shell::screen::choose_game) {
        // Skip the games that are not built, so the cursor rests on one that is.
        shell::menu_key step = k == shell::menu_key::up ? shell::menu_key::up : shell::menu_key::down;
        for (std::size_t n = 0; n < flow_.items().size() && !available(game_of_item(flow_.items()[flow_.cursor()])); ++n)
            flow_.press(step);
    }
    handle(e);
}

void application::handle(shell::flow_event e)
{
    switch (e) {
    case shell::flow_event::none:
    case shell::flow_event::resume: break;
    case shell::flow_event::start_game:
        if (kiosk_ && !kiosk_->start_game()) {
            flow_ = shell::flow(true);
            notice_ = kiosk_->credits() == 0 ? "Insert a coin" : "Not now";
            notice_ticks_ = notice_seconds * tick_rate_;
        } else if (!start_game(flow_.game())) {
            flow_ = shell::flow(options_.kiosk);
        }
        break;
    case shell::flow_event::end_game: finish_game("given up"); break;
    case shell::flow_event::open_settings: settings_menu_ = std::make_unique<shell::settings_menu>(settings_); break;
    case shell::flow_event::enter_name: picker_ = std::make_unique<shell::name_picker>(); break;
    case shell::flow_event::quit: quit_ = true; break;
    case shell::flow_event::start_tour: tour_ = std::make_unique<app::tour>(settings_, factory_, tick_rate_, false); break;
    case shell::flow_event::watch_replay: watch_last(flow_.game()); break;
    case shell::flow_event::review: review_game(); break;
    }
}

bool application::start_game(std::string_view id)
{
    game_ = available(id) ? factory_(id) : nullptr;
    camera_ = false;
    if (!game_) {
        notice_ = "The game '" + std::string(id) + "' is not built into this program";
        notice_ticks_ = notice_seconds * tick_rate_;
        return false;
    }
    std::uint64_t seed = options_.seed + games_started_++;
    game_->reset(settings_, seed);
    recorder_ = std::make_unique<shell::replay_recorder>(shell::make_replay_header(settings_, id, seed));
    recorder_->start(game_->state_hash());
    game_ticks_ = 0;
    return true;
}

void application::finish_game(std::string reason)
{
    shell::trace_record r;
    game_->trace(r);
    std::string id(game_->id());
    last_entry_ = {"", game_ticks_, r.score, settings_.variant(id), reason.empty() ? r.reason : reason};
    last_replay_ = recorder_->recorded();
    save_replay();
    bool qualifies = false;
    for (const auto& t : tables_)
        if (t.game() == id) qualifies = t.qualifies(last_entry_);
    flow_.game_over(qualifies);
    game_ended_ = true;
}

void application::save_replay()
{
    std::string bytes = shell::encode_replay(*last_replay_);
    std::vector<std::string> paths;
    if (!options_.data_dir.empty()) {
        if (std::string e = files_.make_dirs(options_.data_dir); !e.empty()) say(e);
        paths.push_back(options_.data_dir + "/" + last_replay_->header.game + "-last.rhr");
    }
    if (!options_.record_file.empty()) paths.push_back(options_.record_file);
    for (const std::string& path : paths)
        if (std::string e = files_.write_atomic(path, bytes); !e.empty()) say(e);
}

void application::name_done()
{
    last_entry_.name = picker_->name();
    picker_.reset();
    std::string id = last_replay_ ? last_replay_->header.game : std::string(flow_.game());
    for (auto& t : tables_) {
        if (t.game() != id) continue;
        t.insert(last_entry_);
        if (options_.data_dir.empty()) continue;
        std::string e = shell::save_scores(files_, options_.data_dir, t);
        if (!e.empty()) say(e);
    }
    flow_.name_entered();
}

}  // namespace app
