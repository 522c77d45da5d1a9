// The added views in both games: the view key cycles present slice -> spacetime -> dual -> present,
// the projection key switches their cameras, and none of it touches the simulation.
#include <gtest/gtest.h>

#include "ads/game.h"
#include "ds/game.h"
#include "render/canvas.h"
#include "shell/game_settings.h"

namespace {

input::tick_command with(std::initializer_list<input::action> actions)
{
    input::tick_command c;
    for (input::action a : actions) c.buttons |= input::bit(a);
    return c;
}

std::uint64_t frame_hash(const shell::game& g)
{
    render::canvas c(320, 240);
    render::painter p(c.view());
    dynamic_cast<const shell::drawable&>(g).draw(p);
    std::uint64_t h = 1469598103934665603ull;
    for (int y = 0; y < c.height(); ++y)
        for (int x = 0; x < c.width(); ++x) h = (h ^ c.row(y)[x]) * 1099511628211ull;
    return h;
}

void cycle_views(std::unique_ptr<shell::game> g, std::unique_ptr<shell::game> twin, spacetime::added_views& added)
{
    shell::settings s;
    shell::define_game_settings(s);
    g->reset(s, 4);
    twin->reset(s, 4);
    std::vector<std::uint64_t> frames;
    for (int k = 0; k < 3; ++k) {
        for (int i = 0; i < 20; ++i) g->step(with({input::action::thrust_up})), twin->step(with({input::action::thrust_up}));
        EXPECT_EQ(added.shown(), k);
        frames.push_back(frame_hash(*g));
        std::uint64_t before = frames.back();
        g->step(with({input::action::projection}));  // a camera switch in the added views
        twin->step({});
        if (k > 0) {
            EXPECT_NE(frame_hash(*g), before) << k;
        }
        g->step(with({input::action::view}));
        twin->step({});
    }
    EXPECT_EQ(added.shown(), 0);
    EXPECT_NE(frames[0], frames[1]);
    EXPECT_NE(frames[1], frames[2]);
    EXPECT_NE(frames[0], frames[2]);
    EXPECT_EQ(g->state_hash(), twin->state_hash());  // view keys are not part of the simulation
}

}  // namespace

TEST(SpacetimeKeys, AdsViewKeyCyclesAndLeavesTheSimulationAlone)
{
    auto g = std::make_unique<ads::game>();
    spacetime::added_views& added = g->added();
    cycle_views(std::move(g), std::make_unique<ads::game>(), added);
}

TEST(SpacetimeKeys, DsViewKeyCyclesAndLeavesTheSimulationAlone)
{
    auto g = std::make_unique<ds::game>();
    spacetime::added_views& added = g->added();
    cycle_views(std::move(g), std::make_unique<ds::game>(), added);
}
