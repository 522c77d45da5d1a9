// Shift points and shift matrices of the AdS cover against exact identities and the oracle.
#include <gtest/gtest.h>

#include <numbers>

#include "math/ads.h"
#include "math_oracle.h"

using namespace math;

namespace {

constexpr double pi = std::numbers::pi;

void expect_same(const shift_matrix& got, const mat4& wrapped_want, double angle_want, double tol = 1e-9)
{
    EXPECT_NEAR(got.h.value(), angle_want, tol);
    EXPECT_LT(oracle::matrix_gap(wrapped(got), wrapped_want), tol);
    EXPECT_EQ(got.T[2][3], 0);
    EXPECT_GT(got.T[3][3], 0);
}

}  // namespace

TEST(MathShift, SplitsWholeHalfTurnsExactly)
{
    shift s = shift::of(1e4 * pi + 0.3);
    EXPECT_EQ(s.half_turns, 10000);
    EXPECT_NEAR(s.rest, 0.3, 1e-11);
    shift t = shift::of(-2.5 * pi);
    EXPECT_EQ(t.half_turns, -2);
    EXPECT_NEAR(t.rest, -0.5 * pi, 1e-15);
    shift u = s + t;
    EXPECT_EQ(u.half_turns, 9998);
    EXPECT_LE(std::fabs(u.rest), pi / 2);
    EXPECT_NEAR((s - s).value(), 0, 1e-300);
}

TEST(MathShift, TimeShiftsAddForHugeShifts)
{
    for (double a : {1e4 * pi, -1e4 * pi + 0.7, 3.3e4, 12345.678}) {
        for (double b : {1e4 * pi - 0.2, -2.2e4, 0.4}) {
            shift_matrix ab = compose(time_shift(a), time_shift(b));
            shift want = shift::of(a) + shift::of(b);
            EXPECT_EQ(ab.h.half_turns, want.half_turns);
            EXPECT_NEAR(ab.h.rest, want.rest, 1e-15);
            EXPECT_LT(oracle::matrix_gap(ab.T, mat4::identity()), 1e-15);
        }
    }
}

TEST(MathShift, TimeShiftMovesOriginAlongItsWorldline)
{
    shift_point p = apply(time_shift(2.5), shift_point{});
    EXPECT_NEAR(p.h.value(), 2.5, 1e-15);
    vec4 x = wrapped(p);
    EXPECT_NEAR(x[2], std::sin(2.5), 1e-15);
    EXPECT_NEAR(x[3], std::cos(2.5), 1e-15);
}

TEST(MathShift, ProductsAgreeWithTheOracle)
{
    std::mt19937_64 rng(7);
    for (int n = 0; n < 1000; ++n) {
        std::vector<factor> fs = oracle::random_ads_factors(rng);
        oracle::event e = oracle::image(fs);
        expect_same(product_lift(fs), product_matrix(fs), e.angle);
    }
}

TEST(MathShift, CompositionAgreesWithTheOracle)
{
    std::mt19937_64 rng(5);
    for (int n = 0; n < 3000; ++n) {
        std::vector<factor> a = oracle::random_ads_factors(rng), b = oracle::random_ads_factors(rng);
        std::vector<factor> ab = oracle::concat(a, b);
        oracle::event e = oracle::image(ab);
        expect_same(compose(product_lift(a), product_lift(b)), product_matrix(ab), e.angle);
        shift_point p = apply(product_lift(a), apply(product_lift(b), shift_point{}));
        EXPECT_NEAR(p.h.value(), e.angle, 1e-9);
        EXPECT_LT(oracle::point_gap(wrapped(p), e.x), 1e-9);
    }
}

TEST(MathShift, InverseUndoesTheProduct)
{
    std::mt19937_64 rng(11);
    for (int n = 0; n < 300; ++n) {
        std::vector<factor> fs = oracle::random_ads_factors(rng);
        fs.push_back({factor_kind::m, 1e4 * pi * (n % 3 - 1)});
        shift_matrix a = product_lift(fs);
        shift_matrix id = compose(inverse(a), a);
        EXPECT_EQ(id.h.half_turns, 0);
        EXPECT_NEAR(id.h.rest, 0, 1e-9);
        // a^-1 a loses digits in proportion to the square of a's entries
        double size = oracle::max_entry(a.T) * oracle::max_entry(a.T);
        EXPECT_LT(oracle::matrix_gap(id.T, mat4::identity()), 1e-14 * size);
        shift_matrix id2 = compose(a, inverse(a));
        EXPECT_EQ(id2.h.half_turns, 0);
        EXPECT_NEAR(id2.h.rest, 0, 1e-9);
    }
}

TEST(MathShift, CompositionIsAssociative)
{
    std::mt19937_64 rng(13);
    for (int n = 0; n < 300; ++n) {
        shift_matrix a = compose(product_lift(oracle::random_ads_factors(rng)), time_shift(1e4 * pi * (n % 5 - 2)));
        shift_matrix b = product_lift(oracle::random_ads_factors(rng));
        shift_matrix c = product_lift(oracle::random_ads_factors(rng));
        shift_matrix l = compose(compose(a, b), c), r = compose(a, compose(b, c));
        EXPECT_NEAR((l.h - r.h).value(), 0, 1e-9);
        EXPECT_LT(oracle::matrix_gap(l.T, r.T), 1e-9);
    }
}

TEST(MathShift, LeftTranslationsCommuteWithTime)
{
    std::mt19937_64 rng(17);
    for (int n = 0; n < 100; ++n) {
        vec4 q = apply(product_lift(oracle::random_ads_factors(rng, 4)), shift_point{}).y;
        mat4 l = left_translation(q);
        EXPECT_LT(isometry_error(ads_signature, l), 1e-12 * oracle::max_entry(l) * oracle::max_entry(l));
        EXPECT_LT(oracle::point_gap(l.column(3), q), 1e-15);
        for (double t : {0.3, 2.0, -5.0}) {
            EXPECT_LT(oracle::matrix_gap(l * time_rotation(t), time_rotation(t) * l), 1e-12);
            EXPECT_LT(oracle::matrix_gap(rotation(0, 1, 0.7) * time_rotation(t), time_rotation(t) * rotation(0, 1, 0.7)), 1e-15);
        }
    }
    // A slice translation does not commute with M^t: it is no substitute.
    mat4 b = slice_translation(vec4{{std::sinh(1.0), 0, 0, std::cosh(1.0)}});
    EXPECT_GT(oracle::matrix_gap(b * time_rotation(1.0), time_rotation(1.0) * b), 0.1);
}

TEST(MathShift, NonFiniteInputPassesThroughWithoutHanging)
{
    shift inf = shift::of(INFINITY);
    EXPECT_TRUE(std::isinf((inf + shift::of(1.0)).value()));
    EXPECT_TRUE(std::isnan(shift::of(NAN).value()));
    EXPECT_EQ(shift::of(1e30).half_turns, 0);
    shift big = shift{3, 0} + shift{0, 40.0};
    EXPECT_NEAR(big.value(), 3 * pi + 40, 1e-12);
    EXPECT_LE(std::fabs(big.rest), pi / 2);
    mat4 broken = mat4::identity();
    broken[0][0] = NAN;
    shift_matrix a = compose(lift(broken), time_shift(2.0));
    EXPECT_TRUE(std::isnan(a.T[0][0]));
}

// The oracle walks the whole way, 10^4 pi of clock included, turning at most 0.2 a step.
TEST(MathShift, HugeShiftsAgreeWithTheOracle)
{
    const std::vector<factor> cases[] = {
        {{factor_kind::l13, 1.2}, {factor_kind::m, 1e4 * pi + 0.3}, {factor_kind::l14, 0.7}},
        {{factor_kind::r34, -1e4 * pi - 1.1}, {factor_kind::l23, -0.9}, {factor_kind::m, 5e3 * pi}, {factor_kind::l24, 1.3}},
        {{factor_kind::l14, 1.5}, {factor_kind::l13, 1.5}, {factor_kind::m, -1e4 * pi + 2.0}, {factor_kind::l24, -1.0}},
    };
    for (const std::vector<factor>& fs : cases) {
        oracle::event e = oracle::image(fs, oracle::pace{0.15, 0.2});
        shift_matrix a = product_lift(fs);
        EXPECT_NEAR(a.h.value(), e.angle, 1e-8);
        // The oracle's own angle has summed 10^6 steps; the matrices agree to rounding.
        EXPECT_LT(oracle::matrix_gap(wrapped(a), product_matrix(fs)), 1e-9);
    }
}
