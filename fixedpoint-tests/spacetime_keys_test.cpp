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

// Presses the view key until the first added view shows (after the game's own views), then
// through the added views back to the game's own first view. The projection key is pressed only
// while an added view shows (in a game's own views it may start the paused camera, which is
// simulated state).
void cycle_views(std::unique_ptr<shell::game> g, std::unique_ptr<shell::game> twin, spacetime::added_views& added)
{
    shell::settings s;
    shell::define_game_settings(s);
    g->reset(s, 4);
    twin->reset(s, 4);
    auto both = [&](input::tick_command c, input::tick_command t) { g->step(c), twin->step(t); };
    for (int i = 0; i < 20; ++i) both(with({input::action::thrust_up}), with({input::action::thrust_up}));
    std::uint64_t own = frame_hash(*g);
    int presses = 0;
    while (added.shown() == 0 && presses < 10) both(with({input::action::view}), {}), both({}, {}), ++presses;
    ASSERT_EQ(added.shown(), 1) << "after " << presses << " presses";
    std::uint64_t spacetime_frame = frame_hash(*g);
    both(with({input::action::projection}), {}), both({}, {});
    EXPECT_NE(frame_hash(*g), spacetime_frame);  // the other camera
    both(with({input::action::view}), {}), both({}, {});
    EXPECT_EQ(added.shown(), 2);
    std::uint64_t dual_frame = frame_hash(*g);
    EXPECT_NE(dual_frame, spacetime_frame);
    both(with({input::action::view}), {}), both({}, {});
    EXPECT_EQ(added.shown(), 0);
    EXPECT_NE(frame_hash(*g), dual_frame);
    EXPECT_NE(own, spacetime_frame);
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
