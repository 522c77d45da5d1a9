// The program around the games: the shell's screens, menus, kiosk, the
// running game, its replay and the high scores, driven once per tick by the
// player's command and drawn once per frame. Portable: every file goes
// through a host::file_store, every game comes from a shell::game_factory,
// and time is counted in ticks only.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "host/files.h"
#include "input/actions.h"
#include "render/painter.h"
#include "shell/flow.h"
#include "shell/game.h"
#include "shell/highscore.h"
#include "shell/kiosk.h"
#include "shell/menu_input.h"
#include "shell/name_picker.h"
#include "shell/drawable.h"
#include "shell/replay.h"
#include "shell/replay_control.h"
#include "shell/run.h"
#include "shell/settings.h"
#include "shell/settings_menu.h"
#include "shell/startup.h"
#include "app/tour.h"
#include "shell/timeline.h"

namespace app {

class layout;

struct app_options {
    bool kiosk = false;
    std::uint64_t seed = 0;         // the first game's seed; game n gets seed + n
    std::string data_dir;           // high scores and the last replay of each game
    std::string config_file;        // where the settings menu saves ("" : not saved)
    std::string record_file;        // also write every game's replay here ("" : no)
    std::vector<std::string> games; // the ids the factory can build, in menu order
    std::string only_game;          // Play starts this game without the choice (--game)
};

// What the application is showing, for drawing and for tests.
enum class view { menu, playing, demo, service, tour };

// The items of the kiosk's service screen.
std::vector<std::string> service_menu_items();

class application {
public:
    application(shell::settings& s, host::file_store& files, shell::game_factory factory, app_options options);
    ~application();

    // One simulation tick with player 1's command. A non-empty hold_notice
    // (a pad went away) holds the game and is shown instead.
    void tick(const input::tick_command& command, std::string_view hold_notice = {});
    // Plays a replay on screen (--replay, the Replays menu), with the time
    // controls of shell/replay_control.h and the observers of
    // shell/drawable.h; returns "" or why it cannot. It stops at its end or
    // at its first differing hash, paused there; back leaves it (and, when
    // quit_after, the program).
    std::string watch(const shell::replay& r, std::string name, bool quit_after = true);
    // Draws the frame. Every frame starts from frame_background(); with
    // `cleared` the canvas already holds it (the sink cleared it behind its
    // last copy, host::frame_sink::present_and_clear) and is not cleared again.
    void draw(render::painter& p, bool cleared = false) const;
    static std::uint32_t frame_background();

    bool quit() const { return quit_; }
    // A replay shown by watch() differed from its recorded hashes.
    bool diverged() const { return diverged_; }
    // One-line messages for the log (saved files, failures, divergences).
    std::vector<std::string> take_messages();

    const shell::flow& flow() const { return flow_; }
    view current_view() const;
    const shell::game* running() const { return game_.get(); }
    const shell::replay* last_replay() const { return last_replay_ ? &*last_replay_ : nullptr; }
    const shell::score_table& scores(std::string_view game) const;
    bool settings_menu_open() const { return settings_menu_ != nullptr; }
    // What the kiosk supervisor shows (the title outside kiosk mode).
    shell::kiosk_screen cabinet_screen() const { return kiosk_ ? kiosk_->screen() : shell::kiosk_screen::title; }

private:
public:
    // A replay being shown: an attract demo, or one watched (checked as it plays).
    struct demo_state {
        shell::replay recording;
        shell::settings recorded;  // the settings with the recording's applied
        std::unique_ptr<shell::timeline> line;
        shell::replay_control control;
        shell::observer seen_by;
        std::unique_ptr<shell::camera> camera;
        // The ridden object's last event seen (a camera held there) and its name, for when it
        // is gone: destroyed, or no longer on the ship's present slice.
        std::unique_ptr<shell::camera> last_seen;
        std::string seen_name;
        std::string name;
        bool attract = false;
        bool quit_after = true;  // leaving it leaves the program (--replay)
        bool ended = false;      // its end or divergence reached, and said
        bool review = false;     // the paused game so far (the pause menu's Review)
    };
    // The replay on screen, for drawing and tests (null when none).
    const demo_state* watching() const { return demo_.get(); }

private:

    void menu_tick(const input::tick_command& c, const std::vector<shell::menu_key>& keys);
    void play_tick(const input::tick_command& c, const std::vector<shell::menu_key>& keys);
    bool camera_tick(const input::tick_command& c, const std::vector<shell::menu_key>& keys);
    void handle(shell::flow_event e);
    void press_menu(shell::menu_key k);
    bool start_game(std::string_view id);
    void finish_game(std::string reason);
    void save_replay();
    void name_done();
    bool kiosk_tick(const input::tick_command& c);  // true: the input only woke the cabinet
    void kiosk_event(shell::kiosk_event e);
    void close_service();
    void close_settings_menu();
    void start_attract_item();
    std::string show_replay(const shell::replay& r, std::string name, bool quit_after, bool attract);
    void demo_tick(const input::tick_command& c);
    void draw_replay(const layout& l) const;
    void watch_keys(const input::tick_command& c);
    void stop_watching();
    void watch_last(std::string_view id);
    void review_game();
    void service_key(shell::menu_key k);
    bool available(std::string_view id) const;
    void say(std::string message) { messages_.push_back(std::move(message)); }

    shell::settings& settings_;
    host::file_store& files_;
    shell::game_factory factory_;
    app_options options_;
    int tick_rate_;

    shell::flow flow_;
    shell::menu_input menu_keys_;
    std::optional<shell::kiosk> kiosk_;
    std::unique_ptr<shell::settings_menu> settings_menu_;
    std::unique_ptr<shell::name_picker> picker_;

    std::unique_ptr<shell::game> game_;
    std::unique_ptr<shell::replay_recorder> recorder_;
    std::optional<shell::replay> last_replay_;
    std::uint64_t games_started_ = 0;
    std::int64_t game_ticks_ = 0;
    std::uint32_t previous_buttons_ = 0;
    bool camera_ = false;            // the pause menu handed the controls to the game's camera
    bool game_ended_ = false;        // a game has ended and the kiosk is not told yet
    shell::score_entry last_entry_;  // the finished game, for game over and the table

    std::unique_ptr<demo_state> demo_;  // attract demo or --replay playback
    std::unique_ptr<app::tour> tour_;   // the guided tour (from the title, or in the attract mode)
    std::size_t service_cursor_ = 0;
    bool in_service_ = false;
    std::string notice_;             // a short message over the screen
    std::int64_t notice_ticks_ = 0;
    std::string hold_notice_;

    std::vector<shell::score_table> tables_;
    std::vector<std::string> messages_;
    bool quit_ = false;
    bool diverged_ = false;
};

}  // namespace app
