// The log map of the spacetime views against the exponential map and known geodesics.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "math/crossing.h"
#include "math/ds.h"
#include "math/logmap.h"

namespace {

constexpr double pi = 3.141592653589793116;

void expect_tangent(const math::tangent& got, const math::tangent& want, double tolerance)
{
    EXPECT_NEAR(got.x, want.x, tolerance);
    EXPECT_NEAR(got.y, want.y, tolerance);
    EXPECT_NEAR(got.t, want.t, tolerance);
}

}  // namespace

// log(exp(v)) = v for random timelike vectors of proper time up to 10 pi (many refocusings,
// both time directions) and spacelike ones up to distance 4.
TEST(SpacetimeLog, AdsLogInvertsExpInTheCover)
{
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> angle(0, 2 * pi), rapidity(0, 3), time(-10 * pi, 10 * pi), length(0.01, 4);
    for (int i = 0; i < 20000; ++i) {
        double a = angle(rng), r = rapidity(rng);
        math::tangent v;
        if (i % 2 == 0) {
            double z = time(rng);
            if (std::fabs(std::remainder(z, pi)) < 1e-3) continue;  // at a refocusing point every direction arrives
            v = {z * std::sinh(r) * std::cos(a), z * std::sinh(r) * std::sin(a), z * std::cosh(r)};
        } else {
            double z = length(rng);
            double c = std::cosh(r * 0.3), s = std::sinh(r * 0.3);  // spatial unit vectors with a time part
            v = {z * c * std::cos(a), z * c * std::sin(a), z * s * (i % 4 == 1 ? 1 : -1)};
        }
        auto back = math::ads_log(math::ads_exp(v));
        ASSERT_TRUE(back) << i;
        double scale = std::fmax(1, std::fabs(v.t));
        expect_tangent(*back, v, 1e-9 * scale * std::cosh(r));
    }
}

// A missile fired from O along x0 with rapidity a is at F M^s O, F = L_13(a) (code boost(0,2,a)).
// Its log is s (sinh a, 0, cosh a) for every s, also after it has swung back past the ship.
TEST(SpacetimeLog, AdsLogOfAGeodesicIsProperTimeTimesVelocity)
{
    for (double a : {0.0, 0.5, 2.0})
        for (double s : {0.3, 1.4, 2.9, 3.5, 7.0, 20.0, -0.7, -4.0}) {
            math::shift_matrix f = math::lift(math::boost(0, 2, a));
            auto l = math::ads_log(math::worldline_event(f, math::shift::of(s)));
            ASSERT_TRUE(l);
            expect_tangent(*l, {s * std::sinh(a), 0, s * std::cosh(a)}, 1e-9 * std::fmax(1, std::fabs(s)) * std::cosh(a));
        }
}

// The ship's own clock: events on its time axis at proper time s are (0, 0, s), even at the
// refocusing points s = k pi.
TEST(SpacetimeLog, AdsShipAxisIncludingRefocusing)
{
    for (double s : {0.5, pi, 2 * pi, 3 * pi + 0.2, -pi, -2.2}) {
        auto l = math::ads_log(math::worldline_event(math::shift_matrix{}, math::shift::of(s)));
        ASSERT_TRUE(l) << s;
        expect_tangent(*l, {0, 0, s}, 1e-12 * std::fmax(1, std::fabs(s)));
    }
}

// A point of the present slice at distance d in direction a has log d (cos a, sin a, 0); the same
// point one full turn later (a different event of the cover) is reached by no geodesic.
TEST(SpacetimeLog, AdsSpacelikeAndUnreachable)
{
    for (double d : {0.1, 1.0, 3.0}) {
        math::vec4 y{{std::sinh(d) * std::cos(1.0), std::sinh(d) * std::sin(1.0), 0, std::cosh(d)}};
        auto l = math::ads_log(math::canonical(y));
        ASSERT_TRUE(l);
        expect_tangent(*l, {d * std::cos(1.0), d * std::sin(1.0), 0}, 1e-12 * std::cosh(d));
        EXPECT_FALSE(math::ads_log(math::canonical(y, math::shift::of(2 * pi))));
    }
    // Light: the null ray O + u (1, 0, 1, 0) has log u (1, 0, 1), and ads_exp takes it back.
    for (double u : {0.25, 2.0}) {
        auto l = math::ads_log(math::canonical(math::vec4{{u, 0, u, 1}}));
        ASSERT_TRUE(l);
        expect_tangent(*l, {u, 0, u}, 1e-12);
    }
}

// dS: log(exp(v)) = v for timelike vectors up to proper time 4 and spacelike ones up to pi - 0.01;
// events behind the antipode are reached by no geodesic.
TEST(SpacetimeLog, DsLogInvertsExp)
{
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> angle(0, 2 * pi), rapidity(0, 2.5), u(-1, 1);
    for (int i = 0; i < 20000; ++i) {
        double a = angle(rng), r = rapidity(rng), k = u(rng);
        math::tangent v = i % 2 == 0
                              ? math::tangent{4 * k * std::sinh(r) * std::cos(a), 4 * k * std::sinh(r) * std::sin(a),
                                              4 * k * std::cosh(r)}
                              : math::tangent{3.1 * k * std::cosh(0.3 * r) * std::cos(a),
                                              3.1 * k * std::cosh(0.3 * r) * std::sin(a), 3.1 * k * std::sinh(0.3 * r)};
        math::vec4 p = math::ds_exp(v);
        ASSERT_NEAR(math::inner(math::ds_signature, p, p), 1, 1e-9 * std::cosh(4 * r));
        auto back = math::ds_log(p);
        ASSERT_TRUE(back) << i;
        expect_tangent(*back, v, 1e-8 * std::cosh(4 * r) * std::cosh(4 * r));
    }
    EXPECT_FALSE(math::ds_log(math::vec4{{0, 0, -1.5, std::sqrt(1.25)}}));
    // The star's clock seen from the star: L^t_34 O is (0, 0, t).
    for (double t : {-2.0, 0.5, 3.0}) {
        auto l = math::ds_log(math::ds_time(t) * math::ds_origin);
        ASSERT_TRUE(l);
        expect_tangent(*l, {0, 0, t}, 1e-12 * std::cosh(t));
    }
}
