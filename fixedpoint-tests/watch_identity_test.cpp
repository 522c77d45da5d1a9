// Observers name objects by the id the simulation gave them when they appeared, not by their
// place in the list of objects one can ride now: as objects come and go, one id keeps naming
// the same object (its kind and where it was made), and its picture is drawn from that object.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <vector>

#include "ads/game.h"
#include "ads_support.h"
#include "ds/game.h"
#include "render/canvas.h"
#include "shell/game_settings.h"

namespace {

using kind = shell::observer::kind;

input::tick_command swinging_and_firing(int t, int every)
{
    input::tick_command c;
    double a = t * 0.004;
    c.stick_x = static_cast<std::int16_t>(12000 * std::cos(a));
    c.stick_y = static_cast<std::int16_t>(12000 * std::sin(a));
    if (t % every == 0) c.buttons = input::bit(input::action::fire);
    return c;
}

std::vector<std::uint32_t> picture(const shell::watchable& g, const shell::observer& o)
{
    render::canvas frame(160, 120);
    render::painter p(frame.view());
    g.draw_from(p, o, nullptr);
    std::vector<std::uint32_t> out;
    for (int y = 0; y < frame.height(); ++y) out.insert(out.end(), frame.row(y), frame.row(y) + frame.width());
    return out;
}

// How often the id at some list position changed, and how often an id's position changed.
struct churn {
    std::size_t renamed_positions = 0, moved_ids = 0;
    std::vector<std::size_t> last;
    void see(const std::vector<std::size_t>& ids)
    {
        for (std::size_t i = 0; i < std::min(ids.size(), last.size()); ++i) renamed_positions += ids[i] != last[i];
        for (std::size_t i = 0; i < ids.size(); ++i) {
            auto at = std::find(last.begin(), last.end(), ids[i]);
            moved_ids += at != last.end() && static_cast<std::size_t>(at - last.begin()) != i;
        }
        last = ids;
    }
};

TEST(WatchIdentity, AnAdsIdNamesTheSameObjectAsOthersComeAndGo)
{
    ads::game g;
    g.reset(ads_test::game_settings({{"ads.rock_density", "3"}, {"ads.invincibility", "0"}}), 9);
    // id: kind, home tile (by key: a forgotten tile met again may get another id), birth
    std::map<std::size_t, std::tuple<ads::kind, std::uint64_t, double>> made;
    churn c;
    std::size_t checked_pictures = 0;
    for (int t = 0; t < 1200; ++t) {
        g.step(swinging_and_firing(t, 40));
        std::vector<std::size_t> ids = g.object_ids();
        ASSERT_TRUE(std::is_sorted(ids.begin(), ids.end()));
        ASSERT_EQ(ids.size(), g.object_count());
        c.see(ids);
        // Every rideable object's id, from the world's own list (one pass), and g.ridden() for
        // the newest one.
        std::vector<std::size_t> listed;
        for (std::int32_t k : g.watch_list()) {
            const ads::object& o = g.state().objects[static_cast<std::size_t>(k)];
            listed.push_back(o.id);
            auto fingerprint = std::make_tuple(o.what, g.state().tiles.key(o.where.tile), o.life_start);
            auto [at, fresh] = made.emplace(o.id, fingerprint);
            EXPECT_EQ(at->second, fingerprint) << "id " << o.id << " names another object at tick " << t;
        }
        std::sort(listed.begin(), listed.end());
        ASSERT_EQ(listed, ids);
        if (!ids.empty()) {
            std::optional<std::int32_t> k = g.ridden(ids.back());
            ASSERT_TRUE(k);
            EXPECT_EQ(g.state().objects[static_cast<std::size_t>(*k)].id, ids.back());
        }
        if (t % 100 == 99 && !ids.empty()) {
            // The picture from the last id is the one from that object's own present event.
            std::size_t id = ids.back();
            const ads::object& o = g.state().objects[static_cast<std::size_t>(*g.ridden(id))];
            ASSERT_EQ(o.id, id);
            EXPECT_NE(picture(g, {kind::object, id}), picture(g, {})) << "tick " << t;
            ++checked_pictures;
        }
    }
    EXPECT_GT(made.size(), 10u);
    EXPECT_GT(c.renamed_positions, 0u) << "the list changed under the ids (else this test shows nothing)";
    EXPECT_GT(checked_pictures, 5u);
}

TEST(WatchIdentity, ADsIdNamesTheSameObjectAsOthersComeAndGo)
{
    shell::settings s;
    shell::define_game_settings(s);
    ASSERT_EQ(s.set("ds.invincibility", "0"), "");
    ds::game g;
    g.reset(s, 4);
    std::map<std::size_t, std::tuple<ds::object_kind, double, double>> made;  // id: kind, tb, T[0][2]
    churn c;
    std::size_t gone_from_list = 0;
    std::vector<std::size_t> before;
    for (int t = 0; t < 3000; ++t) {
        g.step(swinging_and_firing(t, 50));
        std::vector<std::size_t> ids = g.object_ids();
        ASSERT_EQ(ids.front(), 0u) << "the star first";
        ASSERT_EQ(ids.size(), g.object_count());
        c.see(ids);
        for (std::size_t id : before) gone_from_list += !std::binary_search(ids.begin(), ids.end(), id);
        before = ids;
        std::map<std::size_t, const ds::object*> by_id;
        for (const ds::object& o : g.state().objects) by_id[o.id] = &o;
        for (std::size_t id : ids) {
            if (id == 0) continue;
            auto o = by_id.find(id);
            ASSERT_NE(o, by_id.end()) << "id " << id;
            auto fingerprint = std::make_tuple(o->second->kind, o->second->tb, o->second->T[0][2]);
            auto [at, fresh] = made.emplace(id, fingerprint);
            EXPECT_EQ(at->second, fingerprint) << "id " << id << " names another object at tick " << t;
        }
        if (ids.size() > 1) {  // the newest one's name
            const ds::object& o = *by_id[ids.back()];
            EXPECT_EQ(g.observer_name({kind::object, ids.back()}),
                      (o.kind == ds::object_kind::missile ? "missile " : "bullet ") + std::to_string(ids.back()));
        }
    }
    EXPECT_GT(made.size(), 5u);
    EXPECT_GT(gone_from_list, 0u) << "objects left the list (else this test shows nothing)";
    EXPECT_GT(c.renamed_positions + c.moved_ids, 0u);
}

}  // namespace
