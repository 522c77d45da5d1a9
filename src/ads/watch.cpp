// The AdS game as a shell::watchable: a replay seen from the ship, from a rock, a missile or a
// turret (the observer riding it, where its worldline meets the ship's present slice), or from
// a free camera. All of it reads the state; the simulation and its hash never see it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "ads/game.h"
#include "ads/spacetime_view.h"

namespace ads {

namespace {

bool rideable(kind k) { return k == kind::rock || k == kind::missile || k == kind::turret || k == kind::turret_missile; }

const char* name_of(kind k)
{
    switch (k) {
    case kind::rock: return "rock";
    case kind::missile: return "missile";
    case kind::turret: return "turret";
    case kind::turret_missile: return "turret missile";
    case kind::resource: return "resource";
    }
    return "object";
}

// A free camera: an observer of its own (its frame relative to a tile, like the ship's), which
// thrust boosts as the ship's engine would and whose clock R_34 runs at the game's speed.
class flying_camera final : public shell::camera {
public:
    flying_camera(const observer& at, double simspeed, double accel) : eye_(at), simspeed_(simspeed), accel_(accel) {}

    void move(double thrust_x, double thrust_y, double turn, int tick_rate) override
    {
        double real_dt = 1.0 / std::max(1, tick_rate);
        double dt = simspeed_ * real_dt;  // the camera's proper time per watcher tick
        double strength = std::min(1.0, std::hypot(thrust_x, thrust_y));
        if (strength > 0) {
            // As in camera::tick: a boost against the time axis in the thrust direction, in the
            // camera's rest frame (screen x is +y1, screen y is +y2).
            double angle = std::atan2(thrust_y, thrust_x);
            eye_.frame = eye_.frame * math::lift(spin_to(angle) * math::boost(0, 2, accel_ * dt * strength) *
                                                 spin_to(-angle));
        }
        // Half a turn per second at full deflection; spin_to turns counterclockwise on screen.
        if (turn != 0) eye_.frame = eye_.frame * math::lift(spin_to(-turn * std::numbers::pi * real_dt));
        eye_.frame = eye_.frame * math::ship_clock(dt);
        eye_.proper_time += dt;
        math::renormalise(eye_.frame);
    }

    const observer& eye() const { return eye_; }

private:
    observer eye_;
    double simspeed_, accel_;
};

}  // namespace

// Rocks and turrets homed in the generated near tiles, and the missiles in flight, that an
// observer can ride now (alive where they meet the ship's present slice).
std::vector<std::int32_t> game::watch_list() const
{
    std::vector<std::int32_t> out;
    for (const world::near_body& b : world_.bodies_near) out.push_back(b.index);
    for (std::int32_t k : world_.flying) out.push_back(k);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    std::erase_if(out, [this](std::int32_t k) {
        return !rideable(world_.objects[static_cast<std::size_t>(k)].what) || !object_observer(world_, k);
    });
    return out;
}

std::vector<std::size_t> game::object_ids() const
{
    std::vector<std::size_t> out;
    for (std::int32_t k : watch_list()) out.push_back(world_.objects[static_cast<std::size_t>(k)].id);
    std::sort(out.begin(), out.end());
    return out;
}

std::optional<std::int32_t> game::ridden(std::size_t id) const
{
    for (std::int32_t k : watch_list())
        if (world_.objects[static_cast<std::size_t>(k)].id == id) return k;
    return std::nullopt;
}

std::string game::observer_name(const shell::observer& o) const
{
    using what = shell::observer::kind;
    if (o.what == what::free_camera) return "camera";
    if (o.what == what::ship) return "ship";
    std::optional<std::int32_t> k = ridden(o.object);
    if (!k) return "ship";
    return std::string(name_of(world_.objects[static_cast<std::size_t>(*k)].what)) + " " + std::to_string(o.object);
}

std::unique_ptr<shell::camera> game::make_camera(const shell::observer& from) const
{
    observer at = ship_observer(world_);
    if (from.what == shell::observer::kind::object)
        if (std::optional<std::int32_t> k = ridden(from.object))
            if (std::optional<observer> eye = object_observer(world_, *k)) at = *eye;
    return std::make_unique<flying_camera>(at, world_.r.simspeed, world_.r.accel);
}

void game::draw_from(render::painter& p, const shell::observer& o, const shell::camera* c) const
{
    using what = shell::observer::kind;
    if (o.what == what::object)
        if (std::optional<std::int32_t> k = ridden(o.object))
            if (std::optional<observer> eye = object_observer(world_, *k))
                return draw_seen_by(p, *eye, {}, observer_name(o), false);  // the view's name says who looks
    if (o.what == what::free_camera)
        if (auto cam = dynamic_cast<const flying_camera*>(c); cam && near_frame(world_, cam->eye().tile)) {
            char text[96];
            std::snprintf(text, sizeof text, "free camera: proper time %.2f", cam->eye().proper_time / (view_.time_unit > 0 ? view_.time_unit : 1));
            return draw_seen_by(p, cam->eye(), text, "the free camera", true);
        }
    draw(p);
}

// The present slice (or light cone, or the added spacetime views) of `eye`, with the ship's
// recorded worldline drawn where it meets that slice.
void game::draw_seen_by(render::painter& p, const observer& eye, const std::string& status,
                        const std::string& seer, bool camera) const
{
    const math::shift_matrix* tile = near_frame(world_, eye.tile);
    if (added_.shown() && tile) return draw_spacetime(p, world_, added_.opts, added_.shown() == 2, *tile * eye.frame, false);
    draw_view(p, world_, view_, eye, {false, false, true, true, status, seer, camera});
}

}  // namespace ads
