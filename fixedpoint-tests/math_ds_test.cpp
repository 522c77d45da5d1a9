// de Sitter: the star's clock, frames relative to it, and crossings with the slice and cones.
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "math/ds.h"
#include "math/factor.h"
#include "math_oracle.h"

using namespace math;

namespace {

constexpr double pi = std::numbers::pi;

// A random dS isometry: sphere rotations and boosts of moderate size.
mat4 random_ds(std::mt19937_64& rng)
{
    static constexpr factor_kind kinds[] = {factor_kind::r12, factor_kind::r13, factor_kind::r23,
                                            factor_kind::l14, factor_kind::l24, factor_kind::l34};
    std::uniform_int_distribution<int> which(0, 5), len(1, 5);
    std::uniform_real_distribution<double> angle(-pi, pi), rapidity(-1.5, 1.5);
    std::vector<factor> fs;
    for (int n = len(rng); n > 0; --n) {
        factor_kind k = kinds[which(rng)];
        bool is_boost = k == factor_kind::l14 || k == factor_kind::l24 || k == factor_kind::l34;
        fs.push_back({k, is_boost ? rapidity(rng) : angle(rng)});
    }
    return product_matrix(fs);
}

vec4 on_worldline(const mat4& a, double t) { return a * (ds_time(t) * ds_origin); }

// Sign changes of f on [-12, 12] in steps of `step`, refined by bisection.
template <class F>
std::vector<double> roots(F f, double step)
{
    std::vector<double> found;
    for (double t = -12; t < 12; t += step) {
        double a = t, b = t + step;
        if ((f(a) < 0) == (f(b) < 0)) continue;
        for (int i = 0; i < 60; ++i) {
            double mid = 0.5 * (a + b);
            ((f(mid) < 0) == (f(a) < 0) ? a : b) = mid;
        }
        found.push_back(0.5 * (a + b));
    }
    return found;
}

}  // namespace

TEST(MathDs, TimeMovesTheOriginAlongItsWorldline)
{
    vec4 x = ds_time(0.7) * ds_origin;
    EXPECT_NEAR(x[2], std::cosh(0.7), 1e-15);
    EXPECT_NEAR(x[3], std::sinh(0.7), 1e-15);
    std::mt19937_64 rng(41);
    for (int n = 0; n < 100; ++n) {
        vec4 p = random_ds(rng) * ds_origin;
        EXPECT_NEAR(inner(ds_signature, p, p), 1, 1e-11);
    }
}

TEST(MathDs, SliceCrossingAgreesWithBisection)
{
    std::mt19937_64 rng(42);
    for (int n = 0; n < 500; ++n) {
        mat4 a = random_ds(rng);
        std::optional<ds_crossing> c = ds_slice_crossing(a);
        ASSERT_TRUE(c);
        std::vector<double> r = roots([&](double t) { return on_worldline(a, t)[3]; }, 0.05);
        ASSERT_EQ(r.size(), 1u);
        EXPECT_NEAR(c->t, r[0], 1e-9);
        EXPECT_EQ(c->event[3], 0);
        EXPECT_LT(oracle::point_gap(c->event, on_worldline(a, c->t)), 1e-9);
    }
}

TEST(MathDs, ConeCrossingsAgreeWithBisection)
{
    std::mt19937_64 rng(43);
    int found[2] = {};
    for (int n = 0; n < 300; ++n) {
        mat4 a = random_ds(rng);
        // A worldline through (or grazing) O touches the cone at its vertex: no sign change.
        if (std::fabs(1 - a[2][2] * a[2][2] + a[2][3] * a[2][3]) < 1e-4) continue;
        std::vector<double> r = roots([&](double t) { return on_worldline(a, t)[2] - 1; }, 0.002);
        for (ds_cone which : {ds_cone::past, ds_cone::future}) {
            std::optional<ds_crossing> c = ds_cone_crossing(a, which);
            std::vector<double> want;
            for (double t : r)
                if ((on_worldline(a, t)[3] < 0) == (which == ds_cone::past)) want.push_back(t);
            ASSERT_LE(want.size(), 1u);
            ASSERT_EQ(c.has_value(), want.size() == 1) << n << " t " << (c ? c->t : 0);
            if (!c) continue;
            ++found[which == ds_cone::past];
            EXPECT_NEAR(c->t, want[0], 1e-8);
            EXPECT_NEAR(c->event[2], 1, 1e-9 * oracle::max_entry(a));
            EXPECT_NEAR(inner(ds_signature, c->event, ds_origin), 1, 1e-9 * oracle::max_entry(a));
        }
    }
    EXPECT_GT(found[0], 50);
    EXPECT_GT(found[1], 50);
}

// A comoving object at angle a from the star is seen (its past cone crossing exists) only
// inside the horizon, a < pi/2, and there at star time -log(tan(pi/4 + a/2))... i.e. the light
// left at conformal time -a.
TEST(MathDs, ObjectsBeyondTheHorizonAreNeverSeen)
{
    for (double a : {0.3, 1.0, 1.5}) {
        std::optional<ds_crossing> c = ds_cone_crossing(rotation(0, 2, a), ds_cone::past);
        ASSERT_TRUE(c);
        // conformal time eta with tan(eta) = sinh(t): the light travelled an angle a
        EXPECT_NEAR(std::atan(std::sinh(c->t)), -a, 1e-12);
    }
    // The star's own worldline meets both cones at O, at its time 0.
    for (ds_cone which : {ds_cone::past, ds_cone::future}) {
        std::optional<ds_crossing> c = ds_cone_crossing(ds_time(0.8), which);
        ASSERT_TRUE(c);
        EXPECT_NEAR(c->t, -0.8, 1e-12);
    }
    for (double a : {1.6, 2.5, 3.0}) {
        EXPECT_FALSE(ds_cone_crossing(rotation(0, 2, a), ds_cone::past));
        EXPECT_FALSE(ds_cone_crossing(rotation(0, 2, a), ds_cone::future));
    }
}

TEST(MathDs, RelativeFramesUseOnlyTimeDifferences)
{
    std::mt19937_64 rng(44);
    for (int n = 0; n < 100; ++n) {
        ds_frame viewer{random_ds(rng), 0.4}, object{random_ds(rng), -0.3};
        mat4 full = isometry_inverse(ds_signature, ds_wrapped(viewer)) * ds_wrapped(object);
        EXPECT_LT(oracle::matrix_gap(ds_relative(viewer, object), full), 1e-12);
        // The same pair 600 units of star time later: cosh(600) overflows, the difference does not.
        ds_frame v2{viewer.T, 600.4}, o2{object.T, 599.7};
        EXPECT_LT(oracle::matrix_gap(ds_relative(v2, o2), full), 1e-9);
    }
}

TEST(MathDs, RebaseKeepsTheObjectAndPutsItOnTheStarsSlice)
{
    ds_frame f{rotation(0, 2, 0.4) * ds_time(0.9) * boost(0, 3, 0.2), 1.5};
    std::optional<ds_frame> r = ds_rebase(f);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->T[3][2], 0);
    EXPECT_LT(oracle::matrix_gap(ds_wrapped(*r), ds_wrapped(f)), 1e-12);
    EXPECT_FALSE(ds_rebase({rotation(0, 2, 1.4) * ds_time(2.0), 0}));
}

TEST(MathDs, LightRayIsTheLimitOfFastWorldlines)
{
    std::mt19937_64 rng(45);
    for (int n = 0; n < 200; ++n) {
        mat4 a = random_ds(rng);
        std::optional<ds_crossing> light = ds_light_crossing(a);
        std::optional<ds_crossing> fast = ds_slice_crossing(a * boost(0, 3, 16));
        ASSERT_EQ(light.has_value(), fast.has_value());
        if (!light) continue;
        EXPECT_EQ(light->event[3], 0);
        EXPECT_LT(oracle::point_gap(light->event, fast->event), 1e-6);
    }
}
