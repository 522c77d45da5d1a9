// A stand-in for the AdS game in tests of the shell: it reads two of its
// settings, draws from both random streams, integrates the stick and runs
// out of oxygen. glitch_at makes one tick differ, as a desync would.
#pragma once

#include <cstdint>
#include <memory>
#include <string_view>

#include "shell/game.h"
#include "shell/random.h"
#include "shell/state_hash.h"

namespace {

class toy_game final : public shell::game {
public:
    explicit toy_game(std::int64_t glitch_at = -1) : glitch_at_(glitch_at) {}
    std::string_view id() const override { return "ads"; }
    void reset(const shell::settings& s, std::uint64_t seed) override
    {
        accel_ = s.real("ads.accel");
        oxygen_ = s.real("ads.max_oxygen");
        random_ = shell::random_streams(seed);
        tick_ = 0;
        x_ = v_ = 0;
    }
    void step(const input::tick_command& c) override
    {
        v_ += accel_ * c.stick_x / 32767.0 / 120 + random_.gameplay.uniform(-1e-3, 1e-3);
        random_.cosmetic.next_u64();  // particles: must not matter
        x_ += v_ / 120;
        oxygen_ -= 1.0 / 128;  // exact in binary, so the end tick is exact
        if (tick_++ == glitch_at_) x_ += 1e-12;
    }
    std::uint64_t state_hash() const override
    {
        shell::state_hash h;
        h.add(x_);
        h.add(v_);
        h.add(oxygen_);
        h.add(tick_);
        random_.gameplay.hash_into(h);
        return h.value();
    }
    void trace(shell::trace_record& r) const override
    {
        r.game = "ads";
        r.ship_pt = tick_ / 120.0;
        r.oxygen = oxygen_;
        r.score = {x_, 0, 0};
        r.game_over = over();
        r.reason = over() ? "oxygen ran out" : "";
    }
    bool over() const override { return oxygen_ <= 0; }
    std::unique_ptr<shell::game> clone() const override { return std::make_unique<toy_game>(*this); }
    std::size_t footprint() const override { return sizeof(*this); }
    double x() const { return x_; }
    double v() const { return v_; }

private:
    std::int64_t glitch_at_;
    shell::random_streams random_{0};
    double accel_ = 0, oxygen_ = 0, x_ = 0, v_ = 0;
    std::int64_t tick_ = 0;
};

}  // namespace
