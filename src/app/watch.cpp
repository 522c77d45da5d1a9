// Replays on screen: the attract demos, --replay and the Replays menu. A
// watched replay moves along a shell::timeline under the time controls
// (shell/replay_control.h), is checked hash by hash as it first plays, and
// can be seen from the ship, from an object or from a free camera when the
// game is a shell::watchable.
#include <algorithm>
#include <cstdio>
#include <vector>

#include "app/application.h"
#include "app/frame.h"
#include "app/layout.h"

namespace app {

namespace {

// Settings with a replay's recorded values applied; "" or the reason not.
std::string apply_recorded(shell::settings& s, const shell::replay& r)
{
    for (const auto& [key, value] : r.header.settings) {
        if (!s.find(key)) return "the recorded setting '" + key + "' is unknown to this version";
        if (std::string e = s.set(key, value); !e.empty()) return e;
    }
    return {};
}

bool pressed(const input::tick_command& c, std::uint32_t previous, input::action a)
{
    return c.held(a) && (previous & input::bit(a)) == 0;
}

// The free camera's thrust from the direction keys and the stick.
double axis(const input::tick_command& c, input::action minus, input::action plus, std::int16_t stick)
{
    double v = (c.held(plus) ? 1.0 : 0.0) - (c.held(minus) ? 1.0 : 0.0) + stick / 32767.0;
    return std::clamp(v, -1.0, 1.0);
}

bool riding_now(const shell::watchable& w, const shell::observer& o)
{
    std::vector<std::size_t> ids = w.object_ids();
    return std::binary_search(ids.begin(), ids.end(), o.object);
}

}  // namespace

std::string application::watch(const shell::replay& r, std::string name, bool quit_after)
{
    return show_replay(r, std::move(name), quit_after, false);
}

// Attract demos only play forwards: they keep no snapshots.
std::string application::show_replay(const shell::replay& r, std::string name, bool quit_after, bool attract)
{
    if (!available(r.header.game)) return name + ": the game '" + r.header.game + "' is not built into this program";
    auto d = std::make_unique<demo_state>();
    d->recording = r;
    d->name = std::move(name);
    d->quit_after = quit_after;
    d->attract = attract;
    d->recorded = settings_;
    if (std::string e = apply_recorded(d->recorded, r); !e.empty()) return d->name + ": " + e;
    demo_state* state = d.get();
    auto start = [this, state] {
        std::unique_ptr<shell::game> g = factory_(state->recording.header.game);
        g->reset(state->recorded, state->recording.header.seed);
        return g;
    };
    shell::timeline_config config;
    config.memory_cap = attract ? 0 : static_cast<std::size_t>(settings_.integer("replay.rewind_memory")) << 20;
    d->line = std::make_unique<shell::timeline>(d->recording, start, config);
    if (d->line->mismatch()) return d->name + ": " + d->line->mismatch()->message();
    demo_ = std::move(d);
    return {};
}

void application::watch_last(std::string_view id)
{
    std::string path = options_.data_dir + "/" + std::string(id) + "-last.rhr";
    if (options_.data_dir.empty() || !available(id) || !files_.exists(path)) {
        notice_ = "No replay of this game yet: play one first";
        notice_ticks_ = 3 * tick_rate_;
        return;
    }
    host::read_result file = files_.read(path);
    shell::decoded_replay d = shell::decode_replay(file.data, path);
    std::string e = d.value ? watch(*d.value, path, false) : d.error;
    if (e.empty()) return;
    say(e);
    notice_ = e;
    notice_ticks_ = 3 * tick_rate_;
}

// The paused game so far, as a replay starting where the game is now
// (a copy of it: the game itself waits behind the pause menu). The first
// step back re-simulates from the start once, making snapshots as it goes.
void application::review_game()
{
    if (!game_ || !recorder_) return;
    std::string e = show_replay(recorder_->recorded(), "this game", false, false);
    if (!e.empty()) return say(e);
    demo_->line->adopt(game_ticks_, game_->clone());
    demo_->control.pause();
    demo_->review = true;
}

void application::stop_watching()
{
    say(demo_->name + ": stopped at tick " + std::to_string(demo_->line->tick()));
    quit_ = quit_ || demo_->quit_after;
    demo_.reset();
}

namespace {

// The observer after `now` on the observer key: ship, the objects one can ride now by
// increasing id, free camera, ship. From an object that is gone, the next id after it.
shell::observer next_observer(const shell::watchable& w, const shell::observer& now)
{
    using kind = shell::observer::kind;
    if (now.what == kind::free_camera) return {};
    std::vector<std::size_t> ids = w.object_ids();
    auto after = ids.begin();
    if (now.what == kind::object) after = std::upper_bound(ids.begin(), ids.end(), now.object);
    if (after == ids.end()) return {kind::free_camera, 0};
    return {kind::object, *after};
}

}  // namespace

// The observer key (projection: Tab, a pad's X) goes ship, each object by id, free camera,
// ship; the direction keys and the stick fly the camera. A ridden object is followed by its
// id; while it can be ridden, a camera is kept at its event, held there once it is gone.
void application::watch_keys(const input::tick_command& c)
{
    demo_state& d = *demo_;
    auto w = dynamic_cast<const shell::watchable*>(&d.line->current());
    if (!w) return;
    using kind = shell::observer::kind;
    if (pressed(c, previous_buttons_, input::action::projection)) {
        shell::observer next = next_observer(*w, d.seen_by);
        if (next.what == kind::free_camera) d.camera = w->make_camera(d.seen_by);
        else d.camera.reset();
        d.seen_by = d.camera || next.what != kind::free_camera ? next : shell::observer{};
        d.last_seen.reset();
        d.seen_name.clear();
    }
    if (d.seen_by.what == kind::object && riding_now(*w, d.seen_by)) {
        d.last_seen = w->make_camera(d.seen_by);
        d.seen_name = w->observer_name(d.seen_by);
    }
    if (d.camera) {
        double x = axis(c, input::action::thrust_left, input::action::thrust_right, c.stick_x);
        double y = axis(c, input::action::thrust_down, input::action::thrust_up, c.stick_y);
        d.camera->move(x, y, 0, tick_rate_);
    }
}

void application::demo_tick(const input::tick_command& c)
{
    demo_state& d = *demo_;
    if (d.attract) {
        if (d.line->forward()) return;
        demo_.reset();
        kiosk_event(kiosk_->demo_finished());
        return;
    }
    d.control.tick(c, *d.line);
    watch_keys(c);
    if (d.ended) return;
    if (d.review && !d.line->mismatch()) return;  // its end is now: nothing to report there
    if (const auto& m = d.line->mismatch(); m && static_cast<std::int64_t>(m->tick) == d.line->tick()) {
        say(d.name + ": " + m->message());
        diverged_ = true;
    } else if (d.line->tick() == d.line->end()) {
        say(d.name + ": " + std::to_string(d.recording.ticks) + " ticks replayed, every hash matches");
    } else {
        return;
    }
    d.ended = true;
    d.control.pause();
}

namespace {

std::string clock_text(std::int64_t ticks, int rate)
{
    std::int64_t s = ticks / std::max(1, rate);
    char out[32];
    std::snprintf(out, sizeof out, "%lld:%02lld", static_cast<long long>(s / 60), static_cast<long long>(s % 60));
    return out;
}

}  // namespace

// The game as the chosen observer sees it, then a status line on top and
// the keys at the bottom.
void application::draw_replay(const layout& l) const
{
    const demo_state& d = *demo_;
    const shell::game& g = d.line->current();
    auto w = dynamic_cast<const shell::watchable*>(&g);
    bool gone = w && d.seen_by.what == shell::observer::kind::object && !riding_now(*w, d.seen_by);
    if (gone && d.last_seen) w->draw_from(l.painter(), {shell::observer::kind::free_camera, 0}, d.last_seen.get());
    else if (w && d.seen_by.what != shell::observer::kind::ship) w->draw_from(l.painter(), d.seen_by, d.camera.get());
    else draw_game_frame(l.painter(), g, true);  // application::draw has cleared the frame
    int bottom = l.height() - l.line_height();
    if (d.attract) {
        l.text(l.margin(), bottom, "DEMO - press any button", palette::accent);
        return;
    }
    int rate = static_cast<int>(d.recording.header.tick_rate);
    std::string state = d.control.paused() ? "paused" : d.control.speed_text() + (d.control.reverse() ? " backwards" : "");
    std::string status = "REPLAY " + clock_text(d.line->tick(), rate) + "/" + clock_text(d.line->end(), rate) +
                         "  tick " + std::to_string(d.line->tick()) + "  " + state;
    if (gone) status += "  seen by " + (d.seen_name.empty() ? "ship" : d.seen_name + " (gone)");
    else if (w) status += "  seen by " + w->observer_name(d.seen_by);
    // Above the keys, clear of the game's own HUD at the top: a note, then the status.
    std::vector<std::string> note;
    if (d.ended && d.line->mismatch()) note = layout::wrap(d.line->mismatch()->message(), l.columns(0));
    else if (d.review) note = {"the game so far: back returns to the pause menu"};
    else if (d.ended) note = {"end of the replay: every hash matches"};
    if (gone) note.insert(note.begin(), d.last_seen ? d.seen_name + " is gone: the camera stays at its last event"
                                                    : "the object is gone: seen from the ship");
    int y = bottom - l.line_height() * static_cast<int>(note.size() + 1);
    for (const std::string& line : note) {
        l.text(l.margin(), y, line, d.line->mismatch() ? palette::warning : palette::text);
        y += l.line_height();
    }
    l.text(l.margin(), y, layout::fit(status, l.columns(0)), palette::accent);
    std::string keys = d.control.paused() ? "P play  Q/E step  Space direction" : "P pause  Q/E speed  Space direction";
    if (w) keys += "  Tab observer";
    if (d.camera) keys += "  arrows fly";
    l.footer(keys + "  Esc leaves");
}

}  // namespace app
