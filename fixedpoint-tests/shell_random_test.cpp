// The generators and distributions: fixed reference values (so a change of
// algorithm or platform shows), statistics, stream independence, and the
// portable exp/log against the C library.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>

#include "shell/portable_math.h"
#include "shell/random.h"
#include "shell/state_hash.h"

namespace {

TEST(ShellRandom, XoshiroMatchesItsReferenceSequence)
{
    // State 1, 2, 3, 4: the first outputs of the published xoshiro256**
    // reference code are 11520, 0, 1509978240, 1215971899390074240.
    shell::rng r;
    r.set_state({1, 2, 3, 4});
    EXPECT_EQ(r.next_u64(), 11520u);
    EXPECT_EQ(r.next_u64(), 0u);
    EXPECT_EQ(r.next_u64(), 1509978240u);
    EXPECT_EQ(r.next_u64(), 1215971899390074240u);
}

TEST(ShellRandom, SameSeedSameSequenceOtherSeedOrStreamDiffers)
{
    shell::rng a(42, 1), b(42, 1), c(43, 1), d(42, 2);
    int same_c = 0, same_d = 0;
    for (int i = 0; i < 1000; ++i) {
        std::uint64_t x = a.next_u64();
        EXPECT_EQ(x, b.next_u64());
        same_c += x == c.next_u64();
        same_d += x == d.next_u64();
    }
    EXPECT_EQ(same_c, 0);
    EXPECT_EQ(same_d, 0);
}

TEST(ShellRandom, CosmeticDrawsLeaveTheGameplayStreamAlone)
{
    shell::random_streams one(7), two(7);
    for (int i = 0; i < 100; ++i) two.cosmetic.next_u64();
    for (int i = 0; i < 100; ++i) EXPECT_EQ(one.gameplay.next_u64(), two.gameplay.next_u64());
}

TEST(ShellRandom, BelowIsInRangeAndCoversItUniformly)
{
    shell::rng r(1);
    int counts[7] = {};
    for (int i = 0; i < 70000; ++i) {
        std::uint64_t x = r.below(7);
        ASSERT_LT(x, 7u);
        ++counts[x];
    }
    for (int c : counts) EXPECT_NEAR(c, 10000, 400);  // about 4 sigma
    EXPECT_EQ(r.below(0), 0u);
    EXPECT_EQ(r.below(1), 0u);
}

TEST(ShellRandom, BetweenIsInclusiveAndHandlesTheFullRange)
{
    shell::rng r(3);
    std::set<std::int64_t> seen;
    for (int i = 0; i < 1000; ++i) {
        std::int64_t x = r.between(-2, 2);
        ASSERT_GE(x, -2);
        ASSERT_LE(x, 2);
        seen.insert(x);
    }
    EXPECT_EQ(seen.size(), 5u);
    r.between(INT64_MIN, INT64_MAX);  // span 2^64 wraps to 0: must not divide by it
    EXPECT_EQ(r.between(5, 5), 5);
}

TEST(ShellRandom, Uniform01IsInTheHalfOpenUnitIntervalWithMeanOneHalf)
{
    shell::rng r(9);
    double sum = 0;
    for (int i = 0; i < 100000; ++i) {
        double u = r.uniform01();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        sum += u;
    }
    EXPECT_NEAR(sum / 100000, 0.5, 0.004);
}

TEST(ShellRandom, PoissonHasItsMeanAndVariance)
{
    for (double mean : {0.005, 0.25, 3.0, 40.0}) {
        shell::rng r(11);
        const int n = 40000;
        double sum = 0, sum2 = 0;
        for (int i = 0; i < n; ++i) {
            double k = static_cast<double>(r.poisson(mean));
            sum += k;
            sum2 += k * k;
        }
        double m = sum / n, var = sum2 / n - m * m;
        double tolerance = 5 * std::sqrt(mean / n);
        EXPECT_NEAR(m, mean, tolerance) << "mean " << mean;
        EXPECT_NEAR(var, mean, 0.1 * mean + tolerance) << "mean " << mean;
    }
    shell::rng r(1);
    EXPECT_EQ(r.poisson(0), 0);
    EXPECT_EQ(r.poisson(-1), 0);
    EXPECT_EQ(r.poisson(NAN), 0);
}

TEST(ShellRandom, NormalHasItsMeanAndDeviation)
{
    shell::rng r(13);
    const int n = 50000;
    double sum = 0, sum2 = 0;
    for (int i = 0; i < n; ++i) {
        double x = r.normal(2.0, 3.0);
        sum += x;
        sum2 += x * x;
    }
    double m = sum / n, sd = std::sqrt(sum2 / n - m * m);
    EXPECT_NEAR(m, 2.0, 0.06);
    EXPECT_NEAR(sd, 3.0, 0.05);
}

TEST(ShellRandom, DistributionsGiveFixedValuesForAFixedSeed)
{
    // Recorded from this implementation; a change here changes every
    // recorded replay, so it must be deliberate.
    shell::rng r(2026, shell::gameplay_stream);
    shell::state_hash h;
    for (int i = 0; i < 100; ++i) {
        h.add(r.below(1000));
        h.add(r.uniform01());
        h.add(r.poisson(2.5));
        h.add(r.normal());
    }
    EXPECT_EQ(h.value(), 0xc1652c24ac2cfdc1u) << std::hex << h.value();
}

TEST(ShellRandom, PortableExpAndLogAgreeWithTheCLibrary)
{
    shell::rng r(5);
    for (int i = 0; i < 20000; ++i) {
        double x = r.uniform(-700, 700);
        double ours = shell::portable_exp(x), libc = std::exp(x);
        EXPECT_NEAR(ours, libc, 4e-16 * libc) << x;
        double y = std::ldexp(r.uniform(0.5, 1.0), static_cast<int>(r.between(-1000, 1000)));
        EXPECT_NEAR(shell::portable_log(y), std::log(y), 4e-16 * std::fabs(std::log(y)) + 1e-300) << y;
    }
    EXPECT_EQ(shell::portable_exp(0), 1.0);
    EXPECT_EQ(shell::portable_log(1), 0.0);
    EXPECT_EQ(shell::portable_exp(-1000), 0.0);
    EXPECT_TRUE(std::isinf(shell::portable_exp(1000)));
    EXPECT_TRUE(std::isinf(shell::portable_log(0)));
    EXPECT_TRUE(std::isnan(shell::portable_log(-1)));
}

TEST(ShellStateHash, EveryBitOfTheStateMatters)
{
    shell::state_hash base;
    base.add(1.5);
    base.add(std::uint64_t{7});
    std::set<std::uint64_t> seen{base.value()};
    for (int bit = 0; bit < 64; ++bit) {
        shell::state_hash h;
        h.add(std::bit_cast<double>(std::bit_cast<std::uint64_t>(1.5) ^ (1ull << bit)));
        h.add(std::uint64_t{7});
        EXPECT_TRUE(seen.insert(h.value()).second) << bit;
    }
    shell::state_hash zero, negzero;
    zero.add(0.0);
    negzero.add(-0.0);
    EXPECT_NE(zero.value(), negzero.value());
    shell::state_hash ab, a_b;
    ab.add(std::string_view("ab"));
    a_b.add(std::string_view("a"));
    a_b.add(std::string_view("b"));
    EXPECT_NE(ab.value(), a_b.value());
}

}  // namespace
