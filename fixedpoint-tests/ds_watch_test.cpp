// The dS game watched from elsewhere (shell::watchable): from the main star, a bullet or a
// missile, and from a free camera, never changing the simulation or the contacts it records.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ds/draw.h"
#include "ds/game.h"
#include "render/canvas.h"
#include "shell/game_settings.h"

namespace {

using kind = shell::observer::kind;

std::unique_ptr<ds::game> new_game(std::uint64_t seed)
{
    shell::settings s;
    shell::define_game_settings(s);
    EXPECT_EQ(s.set("ds.invincibility", "0"), "");
    auto g = std::make_unique<ds::game>();
    g->reset(s, seed);
    return g;
}

// The recorded input: the stick swinging left and right, a missile every 50 ticks.
input::tick_command recorded(int t)
{
    input::tick_command c;
    c.stick_x = static_cast<std::int16_t>((t / 200) % 2 ? 15000 : -15000);
    if (t % 50 == 0) c.buttons = input::bit(input::action::fire);
    return c;
}

std::vector<std::uint32_t> pixels(const render::canvas& c)
{
    std::vector<std::uint32_t> out;
    for (int y = 0; y < c.height(); ++y)
        for (int x = 0; x < c.width(); ++x) out.push_back(c.row(y)[x]);
    return out;
}

std::vector<std::uint32_t> picture(const ds::game& g, const shell::observer& o, const shell::camera* c = nullptr)
{
    render::canvas frame(320, 240);
    render::painter p(frame.view());
    g.draw_from(p, o, c);
    return pixels(frame);
}

std::size_t differing(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b)
{
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
    return n;
}

// A game played until a bullet crosses the ship's present slice.
std::unique_ptr<ds::game> with_a_bullet(std::uint64_t seed)
{
    auto g = new_game(seed);
    for (int t = 0; t < 3000 && g->watch_list().empty(); ++t) g->step({});
    return g;
}

TEST(DsWatch, ABulletsAndTheStarsFramesDifferFromTheShipsWithThemAtTheCentre)
{
    auto g = with_a_bullet(4);
    std::vector<std::size_t> list = g->watch_list();
    ASSERT_GT(list.size(), 0u);
    ASSERT_EQ(g->object_count(), list.size() + 1);
    std::size_t id = g->state().objects[list[0]].id;
    ASSERT_GT(id, 0u) << "objects are numbered from 1 (0 is the star)";
    shell::observer star{kind::object, 0}, bullet{kind::object, id};
    EXPECT_EQ(g->observer_name(star), "star");
    EXPECT_EQ(g->observer_name(bullet), "bullet " + std::to_string(id));
    auto from_ship = picture(*g, {}), from_star = picture(*g, star), from_bullet = picture(*g, bullet);
    EXPECT_GT(differing(from_ship, from_star), 1000u);
    EXPECT_GT(differing(from_ship, from_bullet), 1000u);
    EXPECT_EQ(from_ship, picture(*g, {kind::object, g->state().next_id})) << "an id not given draws from the ship";
    // Each observer's own worldline meets its present slice at its origin O = e2.
    for (const shell::observer& o : {star, bullet}) {
        std::optional<math::ds_frame> f = g->frame_of(o);
        ASSERT_TRUE(f);
        const ds::object& b = g->state().objects[list[0]];
        math::ds_frame body = o.object == 0 ? math::ds_frame{} : math::ds_frame{b.T, b.tb};
        auto c = math::ds_slice_crossing(math::ds_relative(*f, body));
        ASSERT_TRUE(c);
        EXPECT_NEAR(c->event[0], 0, 1e-9);
        EXPECT_NEAR(c->event[1], 0, 1e-9);
        EXPECT_NEAR(c->event[2], 1, 1e-9);
    }
    // From the bullet, without that bullet in the world, the centre of the picture changes.
    ds::world without = g->state();
    without.objects.erase(without.objects.begin() + static_cast<std::ptrdiff_t>(list[0]));  // gone ones are erased
    render::canvas c(320, 240);
    render::painter p(c.view());
    ds::draw_view(p, without, g->parameters(), g->view(), {*g->frame_of(bullet), false});
    auto empty = pixels(c);
    std::size_t centre = 120 * 320 + 160;
    EXPECT_NE(empty[centre], from_bullet[centre]);
}

// The test: the same recorded game played twice, once watched from the ship and once
// from the star, a bullet or a missile (cycling) with a free camera beside it, records the same
// contacts at the same proper times and has the same hash every tick.
TEST(DsWatch, WatchingFromAnObjectKeepsTheContactsTheirProperTimesAndTheHash)
{
    auto from_ship = new_game(21), from_object = new_game(21);
    std::unique_ptr<shell::camera> cam = from_object->make_camera({kind::object, 0});
    render::canvas frame(160, 120);
    render::painter p(frame.view());
    struct contact {
        int tick;
        double at;
        std::size_t index;
        bool operator==(const contact&) const = default;
    };
    std::vector<contact> seen_ship, seen_object;
    double last_hit = -1;
    for (int t = 0; t < 1500; ++t) {
        from_ship->step(recorded(t));
        from_object->step(recorded(t));
        for (const ds::contact_event& e : from_ship->state().contacts) seen_ship.push_back({t, e.at, e.index});
        for (const ds::contact_event& e : from_object->state().contacts) seen_object.push_back({t, e.at, e.index});
        if (t % 5 == 0) {
            from_ship->draw_from(p, {}, nullptr);
            std::size_t n = from_object->object_count();
            from_object->draw_from(p, {kind::object, from_object->object_ids()[static_cast<std::size_t>(t / 5) % n]}, nullptr);
            cam->move(-0.4, 0.6, 0.1, 120);
            from_object->draw_from(p, {kind::free_camera, 0}, cam.get());
        }
        ASSERT_EQ(from_ship->state_hash(), from_object->state_hash()) << "tick " << t;
        last_hit = from_object->state().last_hit_time;
    }
    EXPECT_GT(seen_ship.size() + static_cast<std::size_t>(from_ship->state().hits), 0u) << "something collided";
    EXPECT_TRUE(seen_ship == seen_object);
    EXPECT_EQ(from_ship->state().last_hit_time, last_hit);
    EXPECT_EQ(from_ship->state().last_crash_time, from_object->state().last_crash_time);
}

TEST(DsWatch, AFreeCameraMovedByThrustChangesThePictureNotTheState)
{
    auto g = with_a_bullet(8);
    std::uint64_t hash = g->state_hash();
    std::unique_ptr<shell::camera> cam = g->make_camera({}), coasting = g->make_camera({});
    shell::observer free{kind::free_camera, 0};
    EXPECT_EQ(g->observer_name(free), "camera");
    auto start = picture(*g, free, cam.get());
    for (int t = 0; t < 120; ++t) cam->move(0, 1, 0, 120), coasting->move(0, 0, 0, 120);
    auto thrust = picture(*g, free, cam.get()), coast = picture(*g, free, coasting.get());
    EXPECT_GT(differing(thrust, start), 100u);
    EXPECT_GT(differing(thrust, coast), 100u) << "thrust changed the camera's velocity, not only its clock";
    EXPECT_EQ(g->state_hash(), hash);
}

}  // namespace
