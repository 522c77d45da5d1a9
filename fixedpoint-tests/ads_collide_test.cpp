// The closed-form first contact against a fine scan of the separation along the worldline.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ads/collide.h"
#include "ads_support.h"
#include "math/crossing.h"

namespace {

// cosh of the body distance of F M^s O from the worldline A M^t O: sqrt(x2^2 + x3^2), x = A^-1 p.
double cosh_distance(const math::mat4& b, double s)
{
    math::vec4 x = std::cos(s) * b.column(3) + std::sin(s) * b.column(2);
    return std::sqrt(x[2] * x[2] + x[3] * x[3]);
}

// The oracle: scan in steps of 1e-4 and bisect the first sign change.
std::optional<double> scanned_contact(const math::mat4& b, double radius, double lo, double hi)
{
    double limit = std::cosh(radius);
    if (cosh_distance(b, lo) <= limit) return lo;
    const double step = 1e-4;
    for (double s = lo; s < hi; s += step) {
        double e = std::fmin(hi, s + step);
        if (cosh_distance(b, e) > limit) continue;
        double a = s;
        for (int i = 0; i < 60; ++i) {
            double m = (a + e) / 2;
            (cosh_distance(b, m) <= limit ? e : a) = m;
        }
        return e;
    }
    return std::nullopt;
}

math::mat4 random_relative_frame(std::mt19937_64& g)
{
    std::uniform_real_distribution<double> angle(0, 2 * std::numbers::pi), dist(0, 1.5), rap(0, 5);
    return math::wrapped(math::lift(math::left_translation(ads_test::slice_point(dist(g), angle(g)))) *
                         math::time_shift(angle(g)) * math::lift(ads::spin_to(angle(g))) *
                         math::lift(math::boost(0, 2, rap(g))));
}

TEST(AdsCollide, FirstContactAgreesWithAFineScan)
{
    std::mt19937_64 g(7);
    int hits = 0, misses = 0;
    for (int i = 0; i < 300; ++i) {
        math::mat4 b = random_relative_frame(g);
        double lo = std::uniform_real_distribution<double>(-1, 1)(g), hi = lo + 1.5;
        auto fast = ads::first_contact(b, 0.2, lo, hi);
        auto slow = scanned_contact(b, 0.2, lo, hi);
        ASSERT_EQ(fast.has_value(), slow.has_value()) << i;
        if (!fast) {
            ++misses;
            continue;
        }
        ASSERT_NEAR(*fast, *slow, 1e-9) << i;
        ++hits;
    }
    EXPECT_GT(hits, 30);  // both outcomes are exercised
    EXPECT_GT(misses, 30);
}

// At rapidity 5 a point crosses a rock of radius 0.11 in about 0.003 of its proper time: a
// per-tick sample at the largest step of the game (2 tau / 30 = 0.42) would miss it. The path
// B(5) M^(s - c) O passes O at s = c; there x2^2 + x3^2 = 1 + sin^2(s - c) sinh^2 5, so it
// enters the rock at s = c - asin(sinh R / sinh 5).
TEST(AdsCollide, NoTunnellingAtTheHighestSpeeds)
{
    const double c = 0.2, radius = 0.11;
    for (double angle : {0.0, 1.0, 4.0}) {
        math::mat4 b = math::wrapped(math::lift(ads::spin_to(angle) * math::boost(0, 2, 5)) * math::time_shift(-c));
        EXPECT_GT(cosh_distance(b, 0), 10.0);  // sampled at both ends of the step, far outside
        EXPECT_GT(cosh_distance(b, 0.42), 10.0);
        auto s = ads::first_contact(b, radius, 0, 0.42);
        ASSERT_TRUE(s.has_value());
        EXPECT_NEAR(*s, c - std::asin(std::sinh(radius) / std::sinh(5.0)), 1e-12);
    }
}

TEST(AdsCollide, BodyTimeIsTheRocksProperTime)
{
    // A static rock at O: the event M^s O is the rock's own event at proper time s, also past pi.
    for (double s : {0.0, 0.5, 3.0, 40.0})
        EXPECT_NEAR(ads::body_time(math::shift_matrix{}, s), s, 1e-12);
}

}  // namespace
