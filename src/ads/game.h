// The AdS game as the shell runs it: the simulation (shell::game) and its view (shell::drawable).
#pragma once

#include <memory>

#include "ads/view.h"
#include "ads/world.h"
#include "shell/drawable.h"
#include "shell/game.h"

namespace ads {

class game final : public shell::game, public shell::drawable {
public:
    std::string_view id() const override { return "ads"; }
    void reset(const shell::settings& s, std::uint64_t seed) override;
    void step(const input::tick_command& command) override;
    std::uint64_t state_hash() const override;
    void trace(shell::trace_record& r) const override;
    bool over() const override { return world_.game_over; }
    void draw(render::painter& p) const override;
    std::unique_ptr<shell::game> clone() const override { return std::make_unique<game>(*this); }
    // The vectors' contents, hash-table entries at about 64 bytes each, the tiles.
    std::size_t footprint() const override
    {
        const ads::world& w = world_;
        return sizeof(*this) + w.objects.capacity() * sizeof(object) + w.events.capacity() * sizeof(event) +
               w.generated.capacity() + w.lands.capacity() + (w.at_tile.size() + w.near_index.size()) * 64 +
               w.objects.size() * 4 + w.near.capacity() * sizeof(tiling::placed_tile) +
               w.rocks_near.capacity() * sizeof(world::near_rock) + w.flying.capacity() * 4 +
               w.tiles.size() * tiling::tessellation::bytes_per_tile();
    }

    const ads::world& state() const { return world_; }
    ads::world& state() { return world_; }
    view_options& view() { return view_; }

private:
    ads::world world_;
    view_options view_;
    std::uint32_t last_buttons_ = 0;  // for the view keys, which are not part of the simulation
};

std::unique_ptr<shell::game> make_game();

}  // namespace ads
