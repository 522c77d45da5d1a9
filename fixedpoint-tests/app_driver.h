// Drives app::application in tests: a toy game that also draws itself, a
// factory for it, key presses as per-tick commands, and a guarded canvas
// that tells whether anything was drawn outside the picture.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "app/application.h"
#include "app/layout.h"
#include "render/canvas.h"
#include "shell/drawable.h"
#include "shell/game_settings.h"
#include "shell_toy_game.h"

namespace {

// The toy's free camera: a point of the toy's plane with its own velocity.
struct toy_camera final : shell::camera {
    double x = 0, y = 0, vx = 0, vy = 0;
    void move(double thrust_x, double thrust_y, double, int tick_rate) override
    {
        vx += thrust_x / tick_rate;
        vy += thrust_y / tick_rate;
        x += vx / tick_rate;
        y += vy / tick_rate;
    }
};

// The toy game with a picture: a disc that moves with the game's state,
// seen from the ship, from one of two beacons (at x = -1 and +1) or from a
// free camera.
class drawn_toy final : public shell::game, public shell::drawable, public shell::watchable {
public:
    std::string_view id() const override { return sim_.id(); }
    void reset(const shell::settings& s, std::uint64_t seed) override { sim_.reset(s, seed); }
    void step(const input::tick_command& c) override { sim_.step(c); }
    std::uint64_t state_hash() const override { return sim_.state_hash(); }
    void trace(shell::trace_record& r) const override { sim_.trace(r); }
    bool over() const override { return sim_.over(); }
    std::unique_ptr<shell::game> clone() const override { return std::make_unique<drawn_toy>(*this); }
    std::size_t footprint() const override { return sizeof(*this); }
    void draw(render::painter& p) const override { draw_from(p, {}, nullptr); }

    std::size_t object_count() const override { return 2; }
    std::vector<std::size_t> object_ids() const override { return {0, 1}; }
    std::string observer_name(const shell::observer& o) const override
    {
        using kind = shell::observer::kind;
        return o.what == kind::ship ? "ship" : o.what == kind::object ? "beacon " + std::to_string(o.object) : "camera";
    }
    std::unique_ptr<shell::camera> make_camera(const shell::observer& from) const override
    {
        auto c = std::make_unique<toy_camera>();
        c->x = where(from, nullptr);
        if (from.what == shell::observer::kind::ship) c->vx = sim_.v();
        return c;
    }
    void draw_from(render::painter& p, const shell::observer& o, const shell::camera* c) const override
    {
        int w = p.target().width, h = p.target().height;
        auto cam = dynamic_cast<const toy_camera*>(c);
        double dy = o.what == shell::observer::kind::free_camera && cam ? cam->y : 0;
        double dx = sim_.x() - where(o, c);
        p.clear(0x000010);
        p.fill_circle(render::pt(w / 2.0 + dx * w / 4, h / 2.0 + dy * h / 4), render::fixed::from_int(h / 10 + 1),
                      {0x40a0ff, 255});
    }

private:
    double where(const shell::observer& o, const shell::camera* c) const
    {
        using kind = shell::observer::kind;
        if (o.what == kind::object) return o.object == 0 ? -1.0 : 1.0;
        auto cam = dynamic_cast<const toy_camera*>(c);
        if (o.what == kind::free_camera && cam) return cam->x;
        return sim_.x();
    }

    toy_game sim_;
};

shell::game_factory toy_factory()
{
    return [](std::string_view id) -> std::unique_ptr<shell::game> {
        if (id == "ads") return std::make_unique<drawn_toy>();
        return nullptr;
    };
}

struct app_fixture {
    shell::settings settings;
    host::memory_files files;
    std::unique_ptr<app::application> app;

    explicit app_fixture(bool kiosk = false, std::vector<std::string> games = {"ads"})
    {
        shell::define_game_settings(settings);
        app::app_options o;
        o.kiosk = kiosk;
        o.seed = 5;
        o.data_dir = "/data";
        o.config_file = "/config/relhell.conf";
        o.games = std::move(games);
        app = std::make_unique<app::application>(settings, files, toy_factory(), o);
    }

    void idle(int ticks = 1)
    {
        for (int i = 0; i < ticks; ++i) app->tick({});
    }
    // One press and release of an action, as a player does it.
    void press(input::action a)
    {
        input::tick_command c;
        c.buttons = input::bit(a);
        app->tick(c);
        idle();
    }
};

// A canvas with a guard band of a colour no screen uses around the picture.
struct guarded_canvas {
    static constexpr int guard = 8;
    static constexpr std::uint32_t sentinel = 0x00fe01fd;
    render::canvas whole;
    int width, height;

    guarded_canvas(int w, int h) : whole(w + 2 * guard, h + 2 * guard), width(w), height(h)
    {
        for (int y = 0; y < whole.height(); ++y)
            for (int x = 0; x < whole.width(); ++x) whole.row(y)[x] = sentinel;
    }
    render::image_view picture() { return {whole.row(guard) + guard, width, height, whole.stride()}; }
    bool guard_intact() const
    {
        for (int y = 0; y < whole.height(); ++y)
            for (int x = 0; x < whole.width(); ++x) {
                bool inside = x >= guard && x < guard + width && y >= guard && y < guard + height;
                if (!inside && whole.row(y)[x] != sentinel) return false;
            }
        return true;
    }
    // Pixels of the picture that are not the background.
    long drawn() const
    {
        long n = 0;
        for (int y = guard; y < guard + height; ++y)
            for (int x = guard; x < guard + width; ++x) n += (whole.row(y)[x] & 0xffffff) != app::palette::background;
        return n;
    }
};

}  // namespace
