// The AdS game watched from elsewhere (shell::watchable): from a rock, a missile or a turret,
// and from a free camera, never changing the simulation or the events it records.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ads/game.h"
#include "ads_support.h"
#include "math/crossing.h"
#include "render/canvas.h"

namespace {

using kind = shell::observer::kind;

// The recorded input of a short game: a slowly turning stick and a missile every 40 ticks.
input::tick_command recorded(int t)
{
    input::tick_command c;
    double a = t * 0.004;
    c.stick_x = static_cast<std::int16_t>(12000 * std::cos(a));
    c.stick_y = static_cast<std::int16_t>(12000 * std::sin(a));
    if (t % 40 == 0) c.buttons = input::bit(input::action::fire);
    return c;
}

shell::settings busy() { return ads_test::game_settings({{"ads.rock_density", "3"}, {"ads.invincibility", "0"}}); }

std::vector<std::uint32_t> pixels(const render::canvas& c)
{
    std::vector<std::uint32_t> out;
    for (int y = 0; y < c.height(); ++y)
        for (int x = 0; x < c.width(); ++x) out.push_back(c.row(y)[x]);
    return out;
}

std::vector<std::uint32_t> picture(const ads::game& g, const shell::observer& o, const shell::camera* c = nullptr)
{
    render::canvas frame(320, 240);
    render::painter p(frame.view());
    g.draw_from(p, o, c);
    return pixels(frame);
}

bool same_events(const std::vector<ads::event>& a, const std::vector<ads::event>& b)
{
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].what != b[i].what || a[i].a != b[i].a || a[i].b != b[i].b || a[i].time_a != b[i].time_a ||
            a[i].time_b != b[i].time_b)
            return false;
    return true;
}

TEST(AdsWatch, ARocksFrameDiffersFromTheShipsAndHasTheRockAtTheCentre)
{
    ads::game g;
    g.reset(busy(), 5);
    for (int t = 0; t < 60; ++t) g.step({});
    std::vector<std::int32_t> list = g.watch_list();
    ASSERT_EQ(g.object_count(), list.size());
    ASSERT_GT(list.size(), 0u);
    std::size_t pick = list.size();
    for (std::size_t i = 0; i < list.size(); ++i)
        if (g.state().objects[static_cast<std::size_t>(list[i])].what == ads::kind::rock) pick = i;
    ASSERT_LT(pick, list.size()) << "no rock to ride";
    std::size_t id = g.state().objects[static_cast<std::size_t>(list[pick])].id;
    shell::observer rock{kind::object, id};
    EXPECT_EQ(g.observer_name(rock), "rock " + std::to_string(id));
    auto from_ship = picture(g, {}), from_rock = picture(g, rock);
    EXPECT_EQ(from_ship, picture(g, {kind::object, g.state().objects.size()})) << "an id not given draws from the ship";
    std::size_t differ = 0;
    for (std::size_t i = 0; i < from_ship.size(); ++i) differ += from_ship[i] != from_rock[i];
    EXPECT_GT(differ, 1000u);
    // The same observer over a world without that rock: only then does the centre change.
    ads::world without = g.state();
    without.objects[static_cast<std::size_t>(list[pick])].life_end = -ads::forever;
    std::optional<ads::observer> eye = ads::object_observer(g.state(), list[pick]);
    ASSERT_TRUE(eye);
    render::canvas c(320, 240);
    render::painter p(c.view());
    ads::draw_view(p, without, g.view(), *eye, {false, false, true, true, {}, g.observer_name(rock)});
    auto empty = pixels(c);
    std::size_t centre = 120 * 320 + 160;
    EXPECT_NE(empty[centre], from_rock[centre]);
    EXPECT_EQ(empty[5 * 320 + 5], from_rock[5 * 320 + 5]);  // a corner, far from the rock
}

// The test: the same recorded game played twice, once watched from the ship and once
// from an object (re-chosen as objects come and go) with a free camera flying beside it,
// records the same collisions at the same proper times, and the same hashes every tick.
TEST(AdsWatch, WatchingFromAnObjectKeepsTheEventsTheirProperTimesAndTheHash)
{
    ads::game from_ship, from_object;
    from_ship.reset(busy(), 5);
    from_object.reset(busy(), 5);
    std::unique_ptr<shell::camera> cam = from_object.make_camera({kind::object, 0});
    render::canvas frame(160, 120);
    render::painter p(frame.view());
    std::size_t watched_frames = 0;
    for (int t = 0; t < 1500; ++t) {
        from_ship.step(recorded(t));
        from_object.step(recorded(t));
        if (t % 5 == 0) {
            from_ship.draw_from(p, {}, nullptr);
            std::size_t n = from_object.object_count();
            if (n > 0)
                from_object.draw_from(p, {kind::object, from_object.object_ids()[static_cast<std::size_t>(t) % n]}, nullptr),
                    ++watched_frames;
            cam->move(0.5, -0.3, 0.2, 120);
            from_object.draw_from(p, {kind::free_camera, 0}, cam.get());
        }
        ASSERT_EQ(from_ship.state_hash(), from_object.state_hash()) << "tick " << t;
    }
    const auto& events = from_ship.state().events;
    std::size_t hits = 0;
    for (const ads::event& e : events) hits += e.what == ads::event::type::missile_hit || e.what == ads::event::type::ship_crash;
    EXPECT_GT(hits, 0u) << "the game had collisions";
    EXPECT_GT(watched_frames, 250u);
    EXPECT_TRUE(same_events(events, from_object.state().events));
}

TEST(AdsWatch, AFreeCameraMovedByThrustChangesThePictureNotTheState)
{
    ads::game g;
    g.reset(busy(), 3);
    for (int t = 0; t < 60; ++t) g.step({});
    std::uint64_t hash = g.state_hash();
    std::unique_ptr<shell::camera> cam = g.make_camera({});
    shell::observer free{kind::free_camera, 0};
    EXPECT_EQ(g.observer_name(free), "camera");
    auto start = picture(g, free, cam.get());
    std::unique_ptr<shell::camera> coasting = g.make_camera({});
    for (int t = 0; t < 120; ++t) cam->move(1, 0, 0, 120), coasting->move(0, 0, 0, 120);
    auto thrust = picture(g, free, cam.get()), coast = picture(g, free, coasting.get());
    EXPECT_NE(thrust, start);
    EXPECT_NE(thrust, coast) << "thrust changed the camera's velocity, not only its clock";
    EXPECT_EQ(g.state_hash(), hash);
}

}  // namespace

namespace {

// The paper's example: a rock that a missile destroyed is gone on the ship's present slice and
// still there on the present slice of some object one can ride.
TEST(AdsWatch, ARockDestroyedForTheShipIsStillAliveForAnotherObserver)
{
    ads::game g;
    g.reset(busy(), 5);
    const ads::world& w = g.state();
    auto time_on_slice = [&](const ads::observer& eye, const ads::object& o) {
        math::shift_matrix f = *ads::near_frame(w, o.where.tile) * o.where.at;
        return math::present_crossing(math::inverse(*ads::near_frame(w, eye.tile) * eye.frame) * f).t.value();
    };
    std::size_t hits = 0, found = 0, seen_events = 0;
    for (int t = 0; t < 1500; ++t) {
        g.step(recorded(t));
        for (; seen_events < w.events.size(); ++seen_events) {
            const ads::event& e = w.events[seen_events];
            if (e.what != ads::event::type::missile_hit) continue;
            const ads::object& rock = w.objects[static_cast<std::size_t>(e.b)];
            ASSERT_TRUE(ads::near_frame(w, rock.where.tile));
            ++hits;
            EXPECT_FALSE(ads::object_observer(w, e.b)) << "gone on the ship's slice";
            EXPECT_GE(time_on_slice(ads::ship_observer(w), rock), rock.life_end);
            for (std::int32_t k : g.watch_list())
                if (time_on_slice(*ads::object_observer(w, k), rock) < rock.life_end) {
                    ++found;
                    break;
                }
        }
    }
    EXPECT_GT(hits, 0u);
    EXPECT_GT(found, 0u);
}

}  // namespace
