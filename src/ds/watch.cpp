// The dS game as a shell::watchable: a replay seen from the ship, from the main star, a bullet
// or a missile (the observer riding it, where its worldline meets the ship's present slice), or
// from a free camera. All of it reads the state; the simulation and its hash never see it.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "ds/dual_view.h"
#include "ds/game.h"

namespace ds {

namespace {

// Moves star time out of T into tb (as the ship's frame is kept): T stays near the identity.
math::ds_frame rebased(math::ds_frame f)
{
    math::ds_renormalise(f.T);
    if (auto c = math::ds_slice_crossing(math::isometry_inverse(math::ds_signature, f.T))) {
        f.T = math::ds_time(-c->t) * f.T;
        f.tb += c->t;
    }
    return f;
}

// A free camera: a frame of its own relative to the star, which thrust boosts as the ship's
// engine would (no fuel) and whose clock L_34 runs at the game's speed, so it keeps drifting.
class flying_camera final : public shell::camera {
public:
    flying_camera(const math::ds_frame& at, double simspeed, double accel) : frame_(at), simspeed_(simspeed), accel_(accel) {}

    void move(double thrust_x, double thrust_y, double turn, int tick_rate) override
    {
        double real_dt = 1.0 / std::max(1, tick_rate);
        double dt = simspeed_ * real_dt;
        double strength = std::min(1.0, std::hypot(thrust_x, thrust_y));
        if (strength > 0) frame_.T = frame_.T * thrust_boost(thrust_x / strength, thrust_y / strength, accel_ * dt * strength);
        // Half a turn per second; rotation(0, 1, a) turns the camera's axes clockwise by a.
        if (turn != 0) frame_.T = frame_.T * math::rotation(0, 1, turn * std::numbers::pi * real_dt);
        frame_.T = frame_.T * math::ds_time(dt);
        frame_ = rebased(frame_);
    }

    const math::ds_frame& frame() const { return frame_; }

private:
    math::ds_frame frame_;
    double simspeed_, accel_;
};

bool rideable(const object& o) { return !o.gone && o.kind != object_kind::pickup; }

// Where object o's worldline meets the ship's present slice: its own proper time there.
std::optional<double> present_time(const world& w, const object& o)
{
    auto c = math::ds_slice_crossing(math::ds_relative(w.ship, {o.T, o.tb}));
    if (!c) return std::nullopt;
    if (o.kind == object_kind::missile && c->t < 0) return std::nullopt;  // not fired yet there
    return c->t;
}

}  // namespace

std::vector<std::size_t> game::watch_list() const
{
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < world_.objects.size(); ++i) {
        const object& o = world_.objects[i];
        if (rideable(o) && in_window(o, world_.ship.tb) && present_time(world_, o)) out.push_back(i);
    }
    return out;
}

std::vector<std::size_t> game::object_ids() const
{
    std::vector<std::size_t> out{0};  // the star
    for (std::size_t k : watch_list()) out.push_back(world_.objects[k].id);
    std::sort(out.begin(), out.end());
    return out;
}

namespace {

// The index of the object with id `id` among `list` (the watch list), if there.
std::optional<std::size_t> find_id(const world& w, const std::vector<std::size_t>& list, std::size_t id)
{
    for (std::size_t k : list)
        if (w.objects[k].id == id) return k;
    return std::nullopt;
}

}  // namespace

std::optional<math::ds_frame> game::frame_of(const shell::observer& o) const
{
    using what = shell::observer::kind;
    if (o.what == what::ship) return world_.ship;
    if (o.what != what::object) return std::nullopt;
    // The star rests at the origin of its own frame: at star time ship.tb it is on the ship's slice.
    if (o.object == 0) return math::ds_frame{math::mat4::identity(), world_.ship.tb};
    std::optional<std::size_t> k = find_id(world_, watch_list(), o.object);
    if (!k) return std::nullopt;
    const object& b = world_.objects[*k];
    std::optional<double> s = present_time(world_, b);
    if (!s) return std::nullopt;
    return rebased({b.T * math::ds_time(*s), b.tb});
}

std::string game::observer_name(const shell::observer& o) const
{
    using what = shell::observer::kind;
    if (o.what == what::free_camera) return "camera";
    if (o.what == what::ship) return "ship";
    if (o.object == 0) return "star";
    std::optional<std::size_t> k = find_id(world_, watch_list(), o.object);
    if (!k) return "ship";
    return std::string(world_.objects[*k].kind == object_kind::missile ? "missile " : "bullet ") + std::to_string(o.object);
}

std::unique_ptr<shell::camera> game::make_camera(const shell::observer& from) const
{
    math::ds_frame at = frame_of(from).value_or(world_.ship);
    return std::make_unique<flying_camera>(at, params_.simspeed, params_.accel);
}

void game::draw_from(render::painter& p, const shell::observer& o, const shell::camera* c) const
{
    using what = shell::observer::kind;
    if (o.what == what::object)
        if (std::optional<math::ds_frame> f = frame_of(o)) return draw_seen_by(p, *f);
    if (o.what == what::free_camera)
        if (auto cam = dynamic_cast<const flying_camera*>(c)) return draw_seen_by(p, cam->frame());
    draw(p);
}

// The chosen slice (or the added spacetime and dual views) of an observer that is not the ship:
// the ship is drawn as its ghost, where its recorded worldline meets that slice.
void game::draw_seen_by(render::painter& p, const math::ds_frame& eye) const
{
    if (added_.shown() == 1) return draw_spacetime(p, world_, params_, added_.opts, eye);
    if (added_.shown() == 2) return draw_dual(p, world_, params_, {added_.klein_ball, ghost_rgba_}, eye);
    draw_view(p, world_, params_, view_, observer{eye, false});
}

}  // namespace ds
