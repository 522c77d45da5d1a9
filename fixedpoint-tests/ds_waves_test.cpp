// dS waves: every pattern, with a fixed seed, puts its bullets where it schedules them.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string_view>

#include "ds/waves.h"
#include "math/ds.h"

using namespace ds;

namespace {

// Where the bullet is on the star's slice at star time `t`: the event, and its distance.
struct seen {
    math::vec4 x;
    double distance;
};

seen on_star_slice(const object& o, double t)
{
    auto c = math::ds_slice_crossing(math::ds_relative({math::mat4::identity(), t}, {o.T, o.tb}));
    EXPECT_TRUE(c);
    math::vec4 x = c ? c->event : math::vec4{};
    return {x, std::atan2(std::hypot(x[0], x[1]), x[2])};
}

std::vector<object> wave(std::string_view name, std::uint64_t seed, double cursor = 100)
{
    auto table = default_patterns();
    for (std::size_t i = 0; i < table.size(); ++i)
        if (name == table[i].name) {
            shell::rng r(seed, shell::gameplay_stream);
            std::vector<object> out;
            double end = emit(table[i], static_cast<std::uint8_t>(i), cursor, 1, r, out);
            EXPECT_GT(end, cursor);
            for (const object& o : out) {
                EXPECT_GT(o.tb, cursor);
                EXPECT_LE(o.tb, end);
                EXPECT_LT(math::isometry_error(math::ds_signature, o.T), 1e-14 * (1 + o.T[3][3] * o.T[3][3]));
            }
            return out;
        }
    ADD_FAILURE() << "no pattern " << name;
    return {};
}

const double pi = std::acos(-1.0);

}  // namespace

TEST(DsWaves, TableHasTheNinePatternsAndTheDeathSpiral)
{
    std::set<std::string_view> names;
    for (const pattern& p : default_patterns()) names.insert(p.name);
    EXPECT_EQ(names.size(), 10u);
    EXPECT_TRUE(names.count("death spiral"));
}

// Death crosses and the machine-gun: every bullet is at the star at its scheduled star time,
// and not before or after (it moves).
TEST(DsWaves, ThroughTheStarPatternsHitItOnTime)
{
    for (auto [name, count] : {std::pair{"death cross of four", 4}, {"death cross of three", 3}, {"machine-gun", -1}, {"death spiral", -1}}) {
        for (std::uint64_t seed : {1, 2, 3}) {
            auto bullets = wave(name, seed);
            if (count > 0) EXPECT_EQ(bullets.size(), static_cast<std::size_t>(count)) << name;
            else EXPECT_GE(bullets.size(), 10u);
            for (const object& o : bullets) {
                auto c = math::ds_slice_crossing(math::ds_relative({math::mat4::identity(), o.tb}, {o.T, o.tb}));
                ASSERT_TRUE(c);
                EXPECT_NEAR(c->t, 0, 1e-9) << name;
                EXPECT_LT(on_star_slice(o, o.tb).distance, 1e-9) << name;
                EXPECT_GT(on_star_slice(o, o.tb + 0.3).distance, 0.05) << name;
            }
        }
    }
}

// The death cross's bullets come in from directions evenly spread around the star.
TEST(DsWaves, DeathCrossDirectionsAreSymmetric)
{
    auto bullets = wave("death cross of three", 7);
    math::vec4 sum{};
    for (const object& o : bullets) sum = sum + on_star_slice(o, o.tb - 0.5).x;
    EXPECT_LT(std::hypot(sum[0], sum[1]), 1e-9);
}

// The rack: rows of seven on a great circle through the star, evenly spaced, the middle one
// through the star at its time.
TEST(DsWaves, RackRowsAreEvenlySpacedThroughTheStar)
{
    auto bullets = wave("rack", 11);
    ASSERT_EQ(bullets.size() % 7, 0u);
    ASSERT_GE(bullets.size(), 21u);
    for (std::size_t row = 0; row < bullets.size(); row += 7) {
        double spacing = on_star_slice(bullets[row + 4], bullets[row + 4].tb).distance;
        EXPECT_GT(spacing, 0.44);
        EXPECT_LT(spacing, 0.76);
        for (int j = -3; j <= 3; ++j) {
            const object& o = bullets[row + 3 + j];
            EXPECT_NEAR(on_star_slice(o, o.tb).distance, std::abs(j) * spacing, 1e-9);
        }
    }
}

// Static field: 100 bullets at rest relative to the star frame, spread over the sphere.
TEST(DsWaves, StaticFieldIsAtRestAndSpread)
{
    auto bullets = wave("static starry field", 5);
    ASSERT_EQ(bullets.size(), 100u);
    math::vec4 mean{};
    for (const object& o : bullets) {
        EXPECT_NEAR(o.T[3][3], 1, 1e-12);  // no velocity relative to the comoving observer
        mean = mean + 0.01 * (o.T * math::ds_origin);
    }
    EXPECT_LT(std::sqrt(mean[0] * mean[0] + mean[1] * mean[1] + mean[2] * mean[2]), 0.3);
}

// Chaotic field: 50 bullets with rapidities (against the comoving observer there) in [0, 3].
TEST(DsWaves, ChaoticFieldRapiditiesInRange)
{
    auto bullets = wave("chaotic starry field", 6);
    ASSERT_EQ(bullets.size(), 50u);
    double largest = 0;
    for (const object& o : bullets) {
        double rapidity = std::acosh(std::fmax(1.0, o.T[3][3]));
        EXPECT_LE(rapidity, 3 + 1e-9);
        largest = std::fmax(largest, rapidity);
    }
    EXPECT_GT(largest, 1.5);
}

// Hyperboloid: a ring at equal distance from its centre, off the star, all at one rapidity.
TEST(DsWaves, HyperboloidIsARingOffTheStar)
{
    auto bullets = wave("hyperboloid", 8);
    ASSERT_GE(bullets.size(), 20u);
    ASSERT_LE(bullets.size(), 29u);
    // The ring's centre: the normalised mean of the points is on the ring's axis.
    math::vec4 sum{};
    for (const object& o : bullets) sum = sum + (o.T * math::ds_origin);
    double n = std::sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]);
    math::vec4 centre = (1 / n) * sum;
    double offset = std::acos(centre[2]);
    EXPECT_GT(offset, 0.149);
    EXPECT_LT(offset, 0.251);
    double ring = -1;
    for (const object& o : bullets) {
        math::vec4 x = o.T * math::ds_origin;
        double d = std::acos(x[0] * centre[0] + x[1] * centre[1] + x[2] * centre[2]);
        if (ring < 0) ring = d;
        EXPECT_NEAR(d, ring, 1e-9);
        EXPECT_NEAR(o.T[3][3], bullets[0].T[3][3], 1e-12);
    }
    EXPECT_GT(ring, 0.349);
    EXPECT_LT(ring, 0.451);
}

// The spirals are null rotations: the divergent one's bullets are with the star in the far past
// and leave it; the convergent one's come in and stay with it in the far future.
TEST(DsWaves, SpiralsMeetTheStarInTheFarPastOrFuture)
{
    for (const math::mat4& n : {divergent_rotation(), convergent_rotation()})
        EXPECT_LT(math::isometry_error(math::ds_signature, n), 1e-15);
    auto out = wave("divergent spiral", 9), in = wave("convergent spiral", 9);
    ASSERT_EQ(out.size(), 45u);
    ASSERT_EQ(in.size(), 45u);
    for (const object& o : out) {
        EXPECT_LT(on_star_slice(o, o.tb - 14).distance, 1e-5);
        EXPECT_LT(on_star_slice(o, o.tb - 14).distance, on_star_slice(o, o.tb - 7).distance);
        EXPECT_GT(on_star_slice(o, o.tb + 2).distance, 0.3);
    }
    for (const object& o : in) {
        EXPECT_LT(on_star_slice(o, o.tb + 14).distance, 1e-5);
        EXPECT_LT(on_star_slice(o, o.tb + 14).distance, on_star_slice(o, o.tb + 7).distance);
        EXPECT_GT(on_star_slice(o, o.tb - 2).distance, 0.3);
    }
}

// The scheduler fills the star time ahead with every pattern, reproducibly from the seed.
TEST(DsWaves, ScheduleCoversAheadWithEveryPattern)
{
    auto make = [](std::uint64_t seed) {
        shell::rng r(seed, shell::gameplay_stream);
        double cursor = 2;
        std::vector<object> out;
        schedule(default_patterns(), 2000, 1, r, cursor, out);
        EXPECT_GE(cursor, 2000);
        return out;
    };
    auto a = make(12), b = make(12), c = make(13);
    std::set<int> used;
    for (const object& o : a) used.insert(o.pattern);
    EXPECT_EQ(used.size(), default_patterns().size());
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].tb, b[i].tb);
    EXPECT_FALSE(a.size() == c.size() && a[0].tb == c[0].tb);
}

// The death spiral: one bullet after another through the star, each at its own scheduled star
// time, their directions turning by the same angle; later, on one slice of the star, they lie
// on an arm whose distance from the star falls with the bullet's lateness and whose direction
// turns with it.
TEST(DsWaves, DeathSpiralUnwindsFromTheStar)
{
    const pattern* spiral = nullptr;
    for (const pattern& p : default_patterns())
        if (std::string_view(p.name) == "death spiral") spiral = &p;
    ASSERT_TRUE(spiral);
    for (std::uint64_t seed : {4, 5}) {
        auto bullets = wave("death spiral", seed);
        ASSERT_GE(bullets.size(), 30u);
        double last = bullets.back().tb + 0.01;
        double previous_distance = 10;
        for (std::size_t k = 0; k < bullets.size(); ++k) {
            const object& o = bullets[k];
            if (k > 0) {
                EXPECT_GT(o.tb, bullets[k - 1].tb);
            }
            seen now = on_star_slice(o, last);
            EXPECT_LT(now.distance, previous_distance);  // the later, the closer
            previous_distance = now.distance;
            if (k == 0) continue;
            seen before = on_star_slice(bullets[k - 1], last);
            double turned = std::remainder(std::atan2(now.x[1], now.x[0]) - std::atan2(before.x[1], before.x[0]), 2 * pi);
            EXPECT_NEAR(std::fabs(turned), spiral->turn, 1e-9);
        }
    }
}
