// The de Sitter game as the shell runs it: settings in, tick commands in, state hash, trace
// and the drawn frame out.
#pragma once

#include <memory>

#include "ds/world.h"
#include "shell/drawable.h"
#include "shell/game.h"

namespace ds {

params params_from(const shell::settings& s);

class game final : public shell::game, public shell::drawable {
public:
    std::string_view id() const override { return "ds"; }
    void reset(const shell::settings& s, std::uint64_t seed) override;
    void step(const input::tick_command& command) override;
    std::uint64_t state_hash() const override;
    void trace(shell::trace_record& r) const override;
    bool over() const override { return ds::over(world_); }
    void draw(render::painter& p) const override;
    std::unique_ptr<shell::game> clone() const override { return std::make_unique<game>(*this); }
    std::size_t footprint() const override { return sizeof(*this) + world_.objects.capacity() * sizeof(object); }

    const world& state() const { return world_; }
    world& state() { return world_; }
    const ds::params& parameters() const { return params_; }

private:
    ds::params params_;
    world world_;
};

// The game; the object is also a shell::drawable (dynamic_cast to reach it).
std::unique_ptr<shell::game> make_game();

// The thrust a tick command asks for: the direction buttons plus the stick, at most 1 long.
controls controls_from(const input::tick_command& c);

}  // namespace ds
