// Turret sight, intercept and firing (see turret.h).
#include "ads/turret.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "ads/world_parts.h"
#include "math/crossing.h"

namespace ads {
namespace {

constexpr double pi = std::numbers::pi;
constexpr int max_shots_per_tick = 4;

math::shift_point origin_of(const math::shift_matrix& a) { return math::apply(a, math::shift_point{}); }

// The turret's missile from its event at its own proper time k, on the intercept.
void shoot(world& w, std::int32_t turret, const math::shift_matrix& eye_home, double direction, double k)
{
    object& t = w.objects[turret];
    t.last_shot = k;
    t.aim = direction;
    object m;
    m.what = kind::turret_missile;
    m.where = {t.where.tile, eye_home * math::lift(spin_to(direction) * math::boost(0, 2, w.r.missile_rapidity))};
    m.life_start = 0;
    m.life_end = pi;
    w.flying.push_back(add_object(w, m));
}

}  // namespace

// The direction the turret would fire in now (at its time c on the ship's present slice), for
// drawing its barrel; it changes nothing in the game.
void track(world& w, const world::near_body& b, double c)
{
    math::shift_matrix eye = b.frame * math::time_shift(c);
    auto seen = latest_seen(w, eye);
    if (!seen) return;
    if (auto aim = solve_intercept(eye, seen->frame, w.r.missile_rapidity)) w.objects[b.index].aim = aim->direction;
}

std::optional<sighting> latest_seen(const world& w, const math::shift_matrix& eye)
{
    // Records come in the order of the ship's proper time, so those in the eye's causal past
    // come first: binary search for the last of them. A record whose tile is no longer near
    // counts as past (it is old and far); if the search ends on one, the turret sees nothing.
    math::shift_point e = origin_of(eye);
    auto frame_of = [&](std::size_t i) -> std::optional<math::shift_matrix> {
        const math::shift_matrix* tile = near_frame(w, w.history[i].state.tile);
        if (!tile) return std::nullopt;
        return *tile * w.history[i].state.at;
    };
    auto seen_before = [&](std::size_t i) {
        auto f = frame_of(i);
        return !f || math::relation(e, origin_of(*f)) == math::causal::past;
    };
    std::size_t lo = 0, hi = w.history.size();  // seen_before holds below lo, fails from hi on
    if (hi == 0 || !seen_before(0)) return std::nullopt;
    lo = 1;
    while (lo < hi) {
        std::size_t mid = lo + (hi - lo) / 2;
        if (seen_before(mid)) lo = mid + 1;
        else hi = mid;
    }
    auto frame = frame_of(lo - 1);
    if (!frame) return std::nullopt;
    auto c = math::cone_crossing(math::inverse(eye) * *frame, math::cone::past);
    if (!c) return std::nullopt;
    double t = c->t.value();
    return sighting{w.history[lo - 1].pt + t, *frame * math::time_shift(t)};
}

std::optional<intercept> solve_intercept(const math::shift_matrix& from, const math::shift_matrix& target,
                                         double rapidity)
{
    math::shift_matrix rel = math::inverse(from) * target;
    math::mat4 m = math::wrapped(rel);
    double k2 = std::tanh(rapidity) * std::tanh(rapidity);
    const double weight[4] = {1, 1, -k2, 0};
    double alpha = 0, beta = 0, gamma = 0;
    for (int i = 0; i < 4; ++i) {
        alpha += weight[i] * m[i][3] * m[i][3];
        beta += weight[i] * m[i][2] * m[i][2];
        gamma += weight[i] * m[i][3] * m[i][2];
    }
    double mean = (alpha + beta) / 2, c = (alpha - beta) / 2, amp = std::hypot(c, gamma);
    if (!(amp > 0) || std::fabs(mean) > amp) return std::nullopt;
    double phi = std::atan2(gamma, c), root = std::acos(-mean / amp);
    // Roots 2u - phi = +-root + 2 pi n, taken in increasing u over two turns.
    double roots[8];
    int count = 0;
    for (int n = -1; n <= 2; ++n)
        for (double sign : {-1.0, 1.0}) roots[count++] = (phi + sign * root + 2 * pi * n) / 2;
    std::sort(roots, roots + count);
    for (double u : roots) {
        if (u < 0 || u > 2 * pi) continue;
        math::shift_point p = math::apply(rel, math::shift_point{math::ads_origin, math::shift::of(u)});
        math::vec4 y = math::wrapped(p);
        double angle = p.h.value();
        if (!(y[2] > 0) || angle <= 0 || angle >= pi) continue;
        double d = std::atan2(y[2] / std::cosh(rapidity), y[3]);
        return intercept{std::atan2(y[1], y[0]), d, u};
    }
    return std::nullopt;
}

void run_turrets(world& w, const math::shift_matrix& f0, const math::shift_matrix& f1)
{
    math::shift_matrix before = math::inverse(f0), after = math::inverse(f1);
    std::size_t n = w.bodies_near.size();  // the list does not grow here
    for (std::size_t i = 0; i < n; ++i) {
        const world::near_body& b = w.bodies_near[i];
        if (w.objects[b.index].what != kind::turret || w.objects[b.index].life_end != forever) continue;
        double c0 = math::present_crossing_time(before * b.frame).value();
        double c1 = math::present_crossing_time(after * b.frame).value();
        int shots = 0;
        for (double k = std::floor(c0) + 1; k <= c1 && shots < max_shots_per_tick; k += 1) {
            if (k < w.objects[b.index].last_shot + 1) continue;
            math::shift_matrix eye = b.frame * math::time_shift(k);
            auto seen = latest_seen(w, eye);
            if (!seen) continue;
            auto aim = solve_intercept(eye, seen->frame, w.r.missile_rapidity);
            if (!aim) continue;
            shoot(w, b.index, w.objects[b.index].where.at * math::time_shift(k), aim->direction, k);
            ++shots;
        }
        track(w, b, c1);
    }
}

}  // namespace ads
