// The replay timeline: every tick reached by going back (from snapshots,
// re-simulated) has the state hash the straight run had at that tick; the
// snapshots stay under their memory cap; reverse play costs a bounded
// number of simulated ticks; a glitch stops the timeline at its first
// differing hash point; a game that cannot be copied still rewinds.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "app/games.h"
#include "shell/game_settings.h"
#include "shell/run.h"
#include "shell/timeline.h"
#include "shell_toy_game.h"

namespace {

shell::settings toy_settings()
{
    shell::settings s;
    shell::define_game_settings(s);
    s.set("ads.max_oxygen", "100tau");  // 80000 ticks before the toy runs out
    return s;
}

input::tick_command command_of(std::int64_t t)
{
    input::tick_command c;
    c.stick_x = static_cast<std::int16_t>((t * 7919) % 65535 - 32767);
    if (t % 50 < 10) c.buttons = input::bit(input::action::fire);
    return c;
}

struct recorded {
    shell::replay replay;
    std::vector<std::uint64_t> hash_at;  // state hash after t ticks
};

recorded record(std::int64_t ticks, std::uint64_t seed = 5)
{
    shell::settings s = toy_settings();
    toy_game g;
    g.reset(s, seed);
    shell::replay_recorder rec(shell::make_replay_header(s, "ads", seed));
    rec.start(g.state_hash());
    recorded out;
    out.hash_at.push_back(g.state_hash());
    for (std::int64_t t = 0; t < ticks; ++t) {
        input::tick_command c = command_of(t);
        g.step(c);
        rec.record(c);
        if (rec.hash_due()) rec.record_hash(g.state_hash());
        out.hash_at.push_back(g.state_hash());
    }
    out.replay = rec.recorded();
    return out;
}

std::function<std::unique_ptr<shell::game>()> toy_start(std::uint64_t seed = 5, std::int64_t glitch_at = -1)
{
    return [=] {
        auto g = std::make_unique<toy_game>(glitch_at);
        g->reset(toy_settings(), seed);
        return g;
    };
}

// The toy without clone(): rewinding must re-simulate from the start.
class uncopyable_toy final : public shell::game {
public:
    std::string_view id() const override { return inner_.id(); }
    void reset(const shell::settings& s, std::uint64_t seed) override { inner_.reset(s, seed); }
    void step(const input::tick_command& c) override { inner_.step(c); }
    std::uint64_t state_hash() const override { return inner_.state_hash(); }
    void trace(shell::trace_record& r) const override { inner_.trace(r); }
    bool over() const override { return inner_.over(); }

private:
    toy_game inner_;
};

TEST(ShellTimeline, EveryTickReachedBackwardsHasTheRecordedState)
{
    recorded r = record(1000);
    shell::timeline tl(r.replay, toy_start(), {50, 1u << 20, 10});
    tl.seek(tl.end());
    ASSERT_EQ(tl.tick(), 1000);
    EXPECT_EQ(tl.current().state_hash(), r.hash_at[1000]);
    for (std::int64_t t = 999; t >= 0; --t) {
        ASSERT_TRUE(tl.back());
        ASSERT_EQ(tl.tick(), t);
        ASSERT_EQ(tl.current().state_hash(), r.hash_at[static_cast<std::size_t>(t)]) << "tick " << t;
    }
    EXPECT_FALSE(tl.back());
    EXPECT_FALSE(tl.mismatch());
    // Forwards again from the start reaches the recorded states too.
    for (std::int64_t t = 1; t <= 1000; ++t) {
        ASSERT_TRUE(tl.forward());
        ASSERT_EQ(tl.current().state_hash(), r.hash_at[static_cast<std::size_t>(t)]);
    }
    EXPECT_FALSE(tl.forward());
}

TEST(ShellTimeline, ReversePlayCostsAFewTicksPerTickShown)
{
    recorded r = record(2400);
    shell::timeline tl(r.replay, toy_start(), {240, 1u << 20, 16});
    tl.seek(tl.end());
    std::int64_t before = tl.ticks_simulated();
    EXPECT_EQ(before, 2400);
    while (tl.back()) {
    }
    // Each interval of 240 ticks is re-simulated once (fine snapshots every
    // 15 ticks), then each step back costs at most 14 more ticks.
    std::int64_t per_tick = (tl.ticks_simulated() - before) / 2400;
    EXPECT_LE(per_tick, 1 + 15);
    EXPECT_GE(per_tick, 1);
}

TEST(ShellTimeline, SnapshotsStayUnderTheirMemoryCap)
{
    recorded r = record(5000);
    std::size_t one = toy_game().footprint();
    shell::timeline tl(r.replay, toy_start(), {10, 6 * one, 8});
    tl.seek(tl.end());
    EXPECT_LE(tl.snapshot_bytes(), 6 * one);
    EXPECT_LE(tl.snapshot_count(), 6u);
    EXPECT_GE(tl.snapshot_count(), 3u);
    EXPECT_GE(tl.snapshot_interval(), 5000 / 6);
    tl.seek(1234);
    EXPECT_EQ(tl.current().state_hash(), r.hash_at[1234]);
    tl.seek(17);
    EXPECT_EQ(tl.current().state_hash(), r.hash_at[17]);
}

TEST(ShellTimeline, StopsAtTheFirstDifferingHashPoint)
{
    recorded r = record(1000);
    // The toy's tick 300 differs: the hash after 301 ticks is the first to
    // differ; the first hash point at or after it is 360 (every 60 ticks).
    shell::timeline tl(r.replay, toy_start(5, 300), {50, 1u << 20, 10});
    tl.seek(tl.end());
    ASSERT_TRUE(tl.mismatch());
    EXPECT_EQ(tl.mismatch()->tick, 360u);
    EXPECT_EQ(tl.tick(), 360);
    EXPECT_FALSE(tl.forward());
    EXPECT_TRUE(tl.back());
    EXPECT_EQ(tl.tick(), 359);
    EXPECT_NE(tl.current().state_hash(), r.hash_at[359]);  // after the glitch
    tl.seek(300);  // up to the glitch: the recorded state
    EXPECT_EQ(tl.current().state_hash(), r.hash_at[300]);
    tl.seek(301);
    EXPECT_NE(tl.current().state_hash(), r.hash_at[301]);
}

TEST(ShellTimeline, AGameThatCannotBeCopiedRewindsFromTheStart)
{
    recorded r = record(300);
    auto start = [] {
        auto g = std::make_unique<uncopyable_toy>();
        g->reset(toy_settings(), 5);
        return g;
    };
    shell::timeline tl(r.replay, start, {10, 1u << 20, 4});
    tl.seek(300);
    EXPECT_EQ(tl.snapshot_count(), 0u);
    tl.seek(123);
    EXPECT_EQ(tl.current().state_hash(), r.hash_at[123]);
    EXPECT_EQ(tl.ticks_simulated(), 300 + 123);
}

TEST(ShellTimeline, CommandsByTickFollowTheRuns)
{
    recorded r = record(400);
    shell::timeline tl(r.replay, toy_start());
    for (std::int64_t t = 0; t < 400; t += 37) {
        input::tick_command c = tl.command_at(t), e = command_of(t);
        EXPECT_EQ(c.stick_x, e.stick_x);
        EXPECT_EQ(c.buttons, e.buttons);
    }
    EXPECT_EQ(tl.command_at(400).buttons, 0u);
}

}  // namespace

// The built-in games' snapshots: after going back through snapshots and
// re-simulation, each reached tick hashes as in the straight run.
TEST(ShellTimelineGames, TheBuiltInGamesRewindToTheRecordedStates)
{
    for (const std::string& id : app::built_in_game_ids()) {
        shell::settings s;
        shell::define_game_settings(s);
        std::unique_ptr<shell::game> g = app::built_in_games()(id);
        g->reset(s, 3);
        shell::replay_recorder rec(shell::make_replay_header(s, id, 3));
        rec.start(g->state_hash());
        std::vector<std::uint64_t> hash_at{g->state_hash()};
        for (std::int64_t t = 0; t < 720 && !g->over(); ++t) {
            input::tick_command c = command_of(t);
            c.buttons |= t % 240 < 60 ? input::bit(input::action::thrust_up) : 0;
            g->step(c);
            rec.record(c);
            if (rec.hash_due()) rec.record_hash(g->state_hash());
            hash_at.push_back(g->state_hash());
        }
        shell::replay r = rec.recorded();
        auto start = [&] {
            std::unique_ptr<shell::game> fresh = app::built_in_games()(id);
            fresh->reset(s, 3);
            return fresh;
        };
        shell::timeline tl(r, start, {100, 64u << 20, 10});
        tl.seek(tl.end());
        EXPECT_FALSE(tl.mismatch()) << id;
        EXPECT_GT(tl.snapshot_count(), 1u) << id << ": the game gives no snapshots";
        for (int k = 0; k < 150 && tl.back(); ++k)
            ASSERT_EQ(tl.current().state_hash(), hash_at[static_cast<std::size_t>(tl.tick())]) << id << " tick " << tl.tick();
        tl.seek(37);
        EXPECT_EQ(tl.current().state_hash(), hash_at[37]) << id;
        tl.seek(tl.end());
        EXPECT_EQ(tl.current().state_hash(), hash_at.back()) << id;
    }
}
