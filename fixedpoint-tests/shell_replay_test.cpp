// Replays: a toy deterministic simulation is recorded, encoded, decoded and
// re-run bit for bit; a perturbed run is caught at the first hash point
// after the change; every truncation and every corrupted byte of a sample
// file is rejected with a message naming the file and a byte position.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "shell/random.h"
#include "shell/replay.h"
#include "shell/state_hash.h"

namespace {

// A stand-in for a game: a ship integrating the stick with a random wind
// from the gameplay stream. perturb_at changes one tick's outcome.
struct toy_sim {
    explicit toy_sim(std::uint64_t seed, std::int64_t perturb_at = -1) : random(seed), perturb_at(perturb_at) {}
    void step(const input::tick_command& c)
    {
        vx += c.stick_x * 1e-6 + random.gameplay.normal(0, 1e-3);
        vy += c.stick_y * 1e-6;
        if (c.held(input::action::fire)) shots += 1 + random.gameplay.poisson(0.5);
        if (tick == perturb_at) vx = std::nextafter(vx, 1e9);
        x += vx;
        y += vy;
        ++tick;
    }
    std::uint64_t hash() const
    {
        shell::state_hash h;
        h.add(x);
        h.add(y);
        h.add(vx);
        h.add(vy);
        h.add(shots);
        random.gameplay.hash_into(h);
        return h.value();
    }
    shell::random_streams random;
    std::int64_t perturb_at;
    std::int64_t tick = 0, shots = 0;
    double x = 0, y = 0, vx = 0, vy = 0;
};

input::tick_command scripted_command(int t)
{
    input::tick_command c;
    if (t % 200 < 120) c.stick_x = 32767;
    if (t % 300 > 250) c.stick_y = -12345;
    if (t % 97 == 0) c.buttons = input::bit(input::action::fire);
    return c;
}

shell::replay record_sample(int ticks, std::uint64_t seed = 99)
{
    shell::replay_header header{"0.1.0", "ads", seed, 120, 30, {{"ads.simspeed", "0.6283"}, {"ads.rock_density", "0.5"}}};
    shell::replay_recorder rec(header);
    toy_sim sim(seed);
    rec.start(sim.hash());
    for (int t = 0; t < ticks; ++t) {
        input::tick_command c = scripted_command(t);
        sim.step(c);
        rec.record(c);
        if (rec.hash_due()) rec.record_hash(sim.hash());
    }
    return rec.recorded();
}

TEST(ShellReplay, RoundTripsThroughTheFileFormat)
{
    shell::replay r = record_sample(1000);
    std::string bytes = shell::encode_replay(r);
    shell::decoded_replay d = shell::decode_replay(bytes, "sample.rhr");
    ASSERT_TRUE(d.value) << d.error;
    const shell::replay& back = *d.value;
    EXPECT_EQ(back.header.program_version, "0.1.0");
    EXPECT_EQ(back.header.game, "ads");
    EXPECT_EQ(back.header.seed, 99u);
    EXPECT_EQ(back.header.tick_rate, 120u);
    EXPECT_EQ(back.header.hash_every, 30u);
    EXPECT_EQ(back.header.settings, r.header.settings);
    EXPECT_EQ(back.ticks, 1000u);
    EXPECT_EQ(back.hashes, r.hashes);
    ASSERT_EQ(back.runs.size(), r.runs.size());
    shell::replay_player p(back);
    for (int t = 0; t < 1000; ++t) {
        input::tick_command c = p.next(), want = scripted_command(t);
        ASSERT_EQ(c.stick_x, want.stick_x) << t;
        ASSERT_EQ(c.stick_y, want.stick_y) << t;
        ASSERT_EQ(c.buttons, want.buttons) << t;
    }
    EXPECT_TRUE(p.done());
    EXPECT_EQ(shell::encode_replay(back), bytes);
}

TEST(ShellReplay, RunsOfIdenticalCommandsAreStoredOnce)
{
    shell::replay_recorder rec({"0.1.0", "ds", 1, 120, 120, {}});
    rec.start(0);
    for (int t = 0; t < 432000; ++t) {  // an hour at 120 ticks per second
        rec.record({});
        if (rec.hash_due()) rec.record_hash(static_cast<std::uint64_t>(t));
    }
    EXPECT_EQ(rec.recorded().runs.size(), 1u);
    std::string bytes = shell::encode_replay(rec.recorded());
    // One run, 3601 hashes of 8 bytes, and a few dozen bytes of header.
    EXPECT_LT(bytes.size(), 3601u * 8 + 64);
}

TEST(ShellReplay, PlaybackOfARecordedGameMatchesEveryHash)
{
    shell::decoded_replay d = shell::decode_replay(shell::encode_replay(record_sample(2000)), "a.rhr");
    ASSERT_TRUE(d.value) << d.error;
    toy_sim sim(d.value->header.seed);
    auto m = shell::first_divergence(
        *d.value, [&](const input::tick_command& c) { sim.step(c); }, [&] { return sim.hash(); });
    EXPECT_FALSE(m) << m->message();
    EXPECT_EQ(sim.tick, 2000);
}

TEST(ShellReplay, AOneUlpChangeIsReportedAtTheNextHashPoint)
{
    shell::replay r = record_sample(2000);
    toy_sim sim(r.header.seed, 1234);  // changes the state during tick 1235
    auto m = shell::first_divergence(
        r, [&](const input::tick_command& c) { sim.step(c); }, [&] { return sim.hash(); });
    ASSERT_TRUE(m);
    EXPECT_EQ(m->tick, 1260u);  // hash points every 30 ticks: 1260 is the first after 1235
    EXPECT_NE(m->expected, m->actual);
    EXPECT_NE(m->message().find("tick 1260"), std::string::npos);
}

TEST(ShellReplay, AnotherSeedDivergesAtTheInitialState)
{
    shell::replay r = record_sample(100);
    toy_sim sim(r.header.seed + 1);
    auto m = shell::first_divergence(
        r, [&](const input::tick_command& c) { sim.step(c); }, [&] { return sim.hash(); });
    ASSERT_TRUE(m);
    EXPECT_EQ(m->tick, 0u);
}

void expect_clean_error(const std::string& bytes, const std::string& what)
{
    shell::decoded_replay d = shell::decode_replay(bytes, "broken.rhr");
    ASSERT_FALSE(d.value) << what << " was accepted";
    ASSERT_EQ(d.error.rfind("broken.rhr: byte ", 0), 0u) << what << ": " << d.error;
    std::size_t pos = std::stoul(d.error.substr(17));
    ASSERT_LE(pos, bytes.size()) << what << ": " << d.error;
}

TEST(ShellReplay, EveryTruncationIsRejectedWithItsPosition)
{
    std::string bytes = shell::encode_replay(record_sample(600));
    for (std::size_t n = 0; n < bytes.size(); ++n) expect_clean_error(bytes.substr(0, n), "truncation at " + std::to_string(n));
    expect_clean_error(bytes + '\0', "a trailing byte");
}

TEST(ShellReplay, EveryCorruptedByteIsRejectedWithItsPosition)
{
    std::string bytes = shell::encode_replay(record_sample(600));
    for (std::size_t i = 0; i < bytes.size(); ++i)
        for (unsigned mask : {0x01u, 0x80u, 0xffu}) {
            std::string bad = bytes;
            bad[i] = static_cast<char>(bad[i] ^ mask);
            expect_clean_error(bad, "byte " + std::to_string(i) + " ^ " + std::to_string(mask));
        }
}

TEST(ShellReplay, ErrorsNameTheFieldAndWhereItIs)
{
    std::string bytes = shell::encode_replay(record_sample(10));
    EXPECT_EQ(shell::decode_replay("RHREPLAX", "x.rhr").error, "x.rhr: byte 0: not a replay file (bad magic)");
    EXPECT_EQ(shell::decode_replay(bytes.substr(0, 9), "x.rhr").error, "x.rhr: byte 8: file ends inside the format version");
    std::string v2 = bytes;
    v2[8] = 2;
    EXPECT_EQ(shell::decode_replay(v2, "x.rhr").error, "x.rhr: byte 8: format version 2 is not supported (this is 1)");
    std::string damaged = bytes;
    damaged[bytes.size() - 12] ^= 1;  // inside the last hash
    EXPECT_EQ(shell::decode_replay(damaged, "x.rhr").error,
              "x.rhr: byte " + std::to_string(bytes.size() - 4) + ": checksum mismatch (the file is damaged)");
}

TEST(ShellReplay, RandomGarbageNeverCrashes)
{
    shell::rng r(17);
    std::string bytes = shell::encode_replay(record_sample(300));
    for (int i = 0; i < 2000; ++i) {
        std::string junk = bytes.substr(0, static_cast<std::size_t>(r.below(bytes.size())));
        for (int k = 0; k < 4; ++k)
            if (!junk.empty()) junk[static_cast<std::size_t>(r.below(junk.size()))] = static_cast<char>(r.next_u32());
        shell::decoded_replay d = shell::decode_replay(junk, "junk.rhr");
        if (!d.value) {
            EXPECT_EQ(d.error.rfind("junk.rhr: byte ", 0), 0u) << d.error;
        }
    }
}

}  // namespace
