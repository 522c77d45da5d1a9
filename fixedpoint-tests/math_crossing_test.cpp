// Worldline crossings with the present slice and light cones, and causal order, in the AdS cover.
#include <gtest/gtest.h>

#include <array>
#include <numbers>

#include "math/crossing.h"
#include "math_oracle.h"

using namespace math;

namespace {

constexpr double pi = std::numbers::pi;

// The crossing is an event of the worldline at its t, with the expected angle.
void expect_on_worldline(const shift_matrix& a, const crossing& c)
{
    shift_point e = worldline_event(a, c.t);
    EXPECT_NEAR((e.h - c.event.h).value(), 0, 1e-9);
    EXPECT_LT(oracle::point_gap(e.y, c.event.y), 1e-9);
}

}  // namespace

TEST(MathCrossing, PresentCrossingAgreesWithTheOracle)
{
    std::mt19937_64 rng(21);
    for (int n = 0; n < 1000; ++n) {
        std::vector<factor> fs = oracle::random_ads_factors(rng);
        shift_matrix a = product_lift(fs);
        crossing c = present_crossing(a);
        oracle::worldline w(fs);
        double t = w.present_time();
        ASSERT_NEAR(c.t.value(), t, 1e-8) << n;
        EXPECT_NEAR(c.event.h.value(), 0, 1e-12);
        EXPECT_EQ(c.event.y[2], 0);
        oracle::event e = w.at(t);
        EXPECT_NEAR(e.angle, 0, 1e-8);
        EXPECT_LT(oracle::point_gap(c.event.y, e.x), 1e-7);
        expect_on_worldline(a, c);
        shift alone = present_crossing_time(a);  // the same bits without the event
        EXPECT_EQ(alone.half_turns, c.t.half_turns);
        EXPECT_EQ(alone.rest, c.t.rest);
    }
}

TEST(MathCrossing, ConeCrossingsAgreeWithTheOracle)
{
    std::mt19937_64 rng(22);
    for (int n = 0; n < 500; ++n) {
        std::vector<factor> fs = oracle::random_ads_factors(rng, 4);
        shift_matrix a = product_lift(fs);
        std::optional<crossing> past = cone_crossing(a, cone::past), future = cone_crossing(a, cone::future);
        ASSERT_TRUE(past && future);
        oracle::worldline w(fs);
        EXPECT_NEAR(past->t.value(), w.past_cone_time(), 1e-7) << n;
        EXPECT_NEAR(future->t.value(), w.future_cone_time(), 1e-7) << n;
        EXPECT_LE(past->event.h.value(), 1e-12);
        EXPECT_GT(past->event.h.value(), -pi / 2);
        EXPECT_GE(future->event.h.value(), -1e-12);
        EXPECT_LT(future->event.h.value(), pi / 2);
        EXPECT_NEAR(wrapped(past->event)[3], 1, 1e-9);
        EXPECT_NEAR(wrapped(future->event)[3], 1, 1e-9);
        expect_on_worldline(a, *past);
        expect_on_worldline(a, *future);
    }
}

TEST(MathCrossing, HugeShiftsMoveTheCrossingExactly)
{
    std::mt19937_64 rng(23);
    for (int n = 0; n < 200; ++n) {
        shift_matrix a = product_lift(oracle::random_ads_factors(rng));
        shift big = shift::of(1e4 * pi * (n % 2 ? 1 : -1) + 0.25 * (n % 7));
        crossing c = present_crossing(a);
        crossing later = present_crossing(compose(a, time_shift(big)));
        EXPECT_NEAR((later.t + big - c.t).value(), 0, 1e-9);
        // M^(k pi) is central: shifting on the left moves the crossing by the same amount.
        shift half_turns{10001, 0};
        crossing left = present_crossing(compose(time_shift(half_turns), a));
        EXPECT_NEAR((left.t + half_turns - c.t).value(), 0, 1e-9);
        std::optional<crossing> cp = cone_crossing(a, cone::past), lp = cone_crossing(compose(a, time_shift(big)), cone::past);
        ASSERT_TRUE(cp && lp);
        EXPECT_NEAR((lp->t + big - cp->t).value(), 0, 1e-9);
        EXPECT_LT(oracle::point_gap(lp->event.y, cp->event.y), 1e-9);
    }
}

namespace {

// The three crossing times of `object` for a viewer at proper time tau on viewer R^tau_34 O.
std::array<double, 3> crossing_times(const shift_matrix& viewer, double tau, const shift_matrix& object)
{
    shift_matrix seen = compose(inverse(compose(viewer, ship_clock(tau))), object);
    return {present_crossing(seen).t.value(), cone_crossing(seen, cone::past)->t.value(),
            cone_crossing(seen, cone::future)->t.value()};
}

// Continuity by refinement: a step that changes a time by more than 0.05 is halved until it
// does not; a jump (say by 2 pi) would need ever smaller steps and fail at the depth limit.
void expect_continuous(const shift_matrix& viewer, const shift_matrix& object, double a, double b,
                       const std::array<double, 3>& at_a, const std::array<double, 3>& at_b, int depth = 0)
{
    bool steep = false;
    for (int k = 0; k < 3; ++k) {
        EXPECT_GE(at_b[k], at_a[k] - 1e-9) << "crossing " << k << " went back at " << a;
        steep = steep || at_b[k] - at_a[k] > 0.05;
    }
    if (!steep) return;
    ASSERT_LT(depth, 30) << "jump at viewer time " << a;
    double mid = 0.5 * (a + b);
    std::array<double, 3> at_mid = crossing_times(viewer, mid, object);
    expect_continuous(viewer, object, a, mid, at_a, at_mid, depth + 1);
    expect_continuous(viewer, object, mid, b, at_mid, at_b, depth + 1);
}

}  // namespace

// The viewer flies along its own worldline (ship clock), with a thrust every 3 units of time;
// the crossing times of an object's worldline move forward continuously, never by 2 pi jumps.
// (A thrust tilts the present slice at once, so only the cones stay continuous across it.)
TEST(MathCrossing, CrossingsAreContinuousAlongTheViewersWorldline)
{
    std::mt19937_64 rng(24);
    for (int n = 0; n < 20; ++n) {
        shift_matrix object = product_lift(oracle::random_ads_factors(rng, 4));
        shift_matrix viewer = product_lift(oracle::random_ads_factors(rng, 3));
        for (int leg = 0; leg < 5; ++leg) {
            std::array<double, 3> last = crossing_times(viewer, 0, object);
            for (int step = 1; step <= 300; ++step) {
                std::array<double, 3> now = crossing_times(viewer, 0.01 * step, object);
                expect_continuous(viewer, object, 0.01 * (step - 1), 0.01 * step, last, now);
                EXPECT_LE(now[1], now[0] + 1e-12);
                EXPECT_GE(now[2], now[0] - 1e-12);
                last = now;
            }
            shift_matrix thrusted = compose(compose(viewer, ship_clock(3.0)), lift(boost(0, 2, 0.3)));
            std::array<double, 3> after = crossing_times(thrusted, 0, object);
            EXPECT_NEAR(after[1], last[1], 1e-9);
            EXPECT_NEAR(after[2], last[2], 1e-9);
            viewer = thrusted;
        }
    }
}

TEST(MathCrossing, TimelikeGeodesicsThroughORefocusAtShiftPi)
{
    std::mt19937_64 rng(25);
    std::uniform_real_distribution<double> dir(-pi, pi), rapidity(0, 6);
    for (int n = 0; n < 1000; ++n) {
        shift_matrix v = lift(rotation(0, 1, dir(rng)) * boost(0, 2, rapidity(rng)));
        shift_point back = worldline_event(v, shift::of(pi));
        EXPECT_NEAR(back.h.value(), pi, 1e-12);
        EXPECT_LT(oracle::point_gap(back.y, ads_origin), 1e-9);
        // Twice around: the same point again, two half turns on.
        shift_point twice = worldline_event(v, shift::of(2 * pi));
        EXPECT_EQ(twice.h.half_turns, 2);
        // Just before and after, the angle is just below and above pi: no jump.
        EXPECT_LT(worldline_event(v, shift::of(pi - 1e-3)).h.value(), pi);
        EXPECT_GT(worldline_event(v, shift::of(pi + 1e-3)).h.value(), pi);
    }
}

TEST(MathCrossing, LightRayIsTheLimitOfFastWorldlines)
{
    std::mt19937_64 rng(26);
    int crossed = 0;
    for (int n = 0; n < 200; ++n) {
        shift_matrix a = product_lift(oracle::random_ads_factors(rng, 3));
        std::optional<crossing> light = light_crossing(a);
        if (!light) continue;
        ++crossed;
        EXPECT_NEAR(light->event.h.value(), 0, 1e-9);
        crossing fast = present_crossing(compose(a, lift(boost(0, 2, 14))));
        EXPECT_LT(oracle::point_gap(fast.event.y, light->event.y), 1e-6) << n;
    }
    EXPECT_GT(crossed, 50);
    // A ray through O itself crosses at O; shifted by a full turn it never does.
    std::optional<crossing> at_o = light_crossing(shift_matrix{});
    ASSERT_TRUE(at_o);
    EXPECT_EQ(at_o->t.value(), 0);
    EXPECT_FALSE(light_crossing(time_shift(2 * pi)));
}

TEST(MathCrossing, RelationAgreesWithTheOracle)
{
    std::mt19937_64 rng(27);
    int counts[3] = {};
    for (int n = 0; n < 2000; ++n) {
        std::vector<factor> f = oracle::random_ads_factors(rng, 4), g = oracle::random_ads_factors(rng, 4);
        oracle::event e = oracle::image(oracle::concat(oracle::inverse_factors(f), g));
        causal want = oracle::in_past(e) ? causal::past : oracle::in_future(e) ? causal::future : causal::elsewhere;
        shift_point pf = apply(product_lift(f), shift_point{}), pg = apply(product_lift(g), shift_point{});
        causal got = relation(pf, pg);
        // On the cone itself (x3 = 1) rounding may decide either way.
        if (std::fabs(e.x[3] - 1) > 1e-9) {
            EXPECT_EQ(got, want) << n;
        }
        counts[static_cast<int>(want)]++;
    }
    for (int c : counts) EXPECT_GT(c, 100);
}

TEST(MathCrossing, RelationOfSimpleEvents)
{
    EXPECT_EQ(relation(shift_point{ads_origin, shift::of(0.3)}), causal::future);
    EXPECT_EQ(relation(shift_point{ads_origin, shift::of(-0.3)}), causal::past);
    EXPECT_EQ(relation(shift_point{ads_origin, shift::of(1e4 * pi)}), causal::future);
    vec4 far{{std::sinh(3.0), 0, 0, std::cosh(3.0)}};
    EXPECT_EQ(relation(shift_point{far, shift::of(1.4)}), causal::elsewhere);
    EXPECT_EQ(relation(shift_point{far, shift::of(1.6)}), causal::future);
    EXPECT_EQ(relation(shift_point{far, shift::of(-1.6)}), causal::past);
}

// The ship's clock R^t_34 and the objects' M^t move O through the same events; only the
// frame there differs, by the spin R^t_12.
TEST(MathCrossing, ShipClockAndTimeShiftReachTheSameEvents)
{
    std::mt19937_64 rng(28);
    std::uniform_real_distribution<double> time(-40, 40);
    for (int n = 0; n < 200; ++n) {
        shift_matrix a = product_lift(oracle::random_ads_factors(rng, 4));
        shift t = shift::of(time(rng));
        shift_point ship = apply(compose(a, ship_clock(t)), shift_point{});
        shift_point object = worldline_event(a, t);
        EXPECT_NEAR((ship.h - object.h).value(), 0, 1e-9);
        EXPECT_LT(oracle::point_gap(ship.y, object.y), 1e-9);
        shift_matrix spin = compose(inverse(compose(a, time_shift(t))), compose(a, ship_clock(t)));
        EXPECT_NEAR(spin.h.value(), 0, 1e-9);
        EXPECT_LT(oracle::matrix_gap(spin.T, rotation(0, 1, -t.value())), 1e-9);
    }
}
