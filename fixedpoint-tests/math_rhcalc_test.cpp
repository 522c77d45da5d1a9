// The rhcalc protocol: answers checked against the step-by-step oracle, errors, and the binary.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>

#include "math/calc.h"
#include "math/ds.h"
#include "math_oracle.h"

using namespace math;

namespace {

std::string command(const std::string& head, const std::vector<factor>& fs)
{
    std::string line = head;
    char buf[64];
    for (const factor& f : fs) {
        std::snprintf(buf, sizeof buf, " %s:%.17g", std::string(factor_name(f.kind)).c_str(), f.value);
        line += buf;
    }
    return line;
}

// The numbers of an answer line; fails the test if there are not `count` of them.
std::vector<double> numbers(const std::string& answer, size_t count)
{
    std::istringstream in(answer);
    std::vector<double> v;
    double x;
    while (in >> x) v.push_back(x);
    EXPECT_TRUE(in.eof()) << answer;
    EXPECT_EQ(v.size(), count) << answer;
    v.resize(count);
    return v;
}

vec4 four(const std::vector<double>& v, size_t from) { return {{v[from], v[from + 1], v[from + 2], v[from + 3]}}; }

// y1..y4 h printed by rhcalc, against the oracle's event.
void expect_event(const std::vector<double>& v, size_t from, const oracle::event& e, double tol)
{
    vec4 y = four(v, from);
    EXPECT_EQ(y[2], 0);
    EXPECT_NEAR(v[from + 4], e.angle, tol);
    EXPECT_LT(oracle::point_gap(time_rotation(shift::of(v[from + 4])) * y, e.x), tol);
}

}  // namespace

TEST(MathRhcalc, PointInverseAndMatrixAgreeWithTheOracle)
{
    std::mt19937_64 rng(51);
    for (int n = 0; n < 2000; ++n) {
        std::vector<factor> fs = oracle::random_ads_factors(rng);
        oracle::event e = oracle::image(fs);
        expect_event(numbers(calc_line(command("ads point", fs)), 5), 0, e, 1e-9);
        expect_event(numbers(calc_line(command("ads inv", fs)), 5), 0, oracle::image(oracle::inverse_factors(fs)), 1e-9);
        std::vector<double> m = numbers(calc_line(command("ads matrix", fs)), 17);
        mat4 t;
        for (int i = 0; i < 16; ++i) t[i / 4][i % 4] = m[i];
        EXPECT_NEAR(m[16], e.angle, 1e-9);
        EXPECT_EQ(t[2][3], 0);
        EXPECT_LT(oracle::matrix_gap(time_rotation(shift::of(m[16])) * t, product_matrix(fs)), 1e-9);
    }
}

TEST(MathRhcalc, CrossingsAgreeWithTheOracle)
{
    std::mt19937_64 rng(52);
    for (int n = 0; n < 300; ++n) {
        std::vector<factor> fs = oracle::random_ads_factors(rng, 4);
        oracle::worldline w(fs);
        std::vector<double> c = numbers(calc_line(command("ads cross", fs)), 6);
        EXPECT_NEAR(c[0], w.present_time(), 1e-8);
        expect_event(c, 1, w.at(c[0]), 1e-8);
        std::vector<double> p = numbers(calc_line(command("ads cone-past", fs)), 6);
        EXPECT_NEAR(p[0], w.past_cone_time(), 1e-7);
        expect_event(p, 1, w.at(p[0]), 1e-8);
        std::vector<double> f = numbers(calc_line(command("ads cone-future", fs)), 6);
        EXPECT_NEAR(f[0], w.future_cone_time(), 1e-7);
        expect_event(f, 1, w.at(f[0]), 1e-8);
    }
}

TEST(MathRhcalc, RelationAgreesWithTheOracle)
{
    std::mt19937_64 rng(53);
    int seen = 0;
    for (int n = 0; n < 1000; ++n) {
        std::vector<factor> f = oracle::random_ads_factors(rng, 4), g = oracle::random_ads_factors(rng, 4);
        oracle::event e = oracle::image(oracle::concat(oracle::inverse_factors(f), g));
        if (std::fabs(e.x[3] - 1) < 1e-9) continue;
        std::string want = oracle::in_past(e) ? "past" : oracle::in_future(e) ? "future" : "elsewhere";
        EXPECT_EQ(calc_line(command("ads relation", f) + " |" + command("", g)), want) << n;
        ++seen;
    }
    EXPECT_GT(seen, 900);
}

TEST(MathRhcalc, HugeShiftsKeepTheirHalfTurns)
{
    std::vector<double> v = numbers(calc_line("ads point M:31415.926535897932 L14:1"), 5);
    EXPECT_NEAR(v[4], 31415.926535897932, 1e-11);
    // The shift point is (L14:1 O, h): M^h in front only adds to the angle.
    EXPECT_NEAR(v[0], std::sinh(1.0), 1e-9);
    std::vector<double> c = numbers(calc_line("ads cross M:31415.926535897932 L14:1"), 6);
    EXPECT_NEAR(c[0], -31415.926535897932, 1e-11);
}

TEST(MathRhcalc, DsPointAndCrossing)
{
    std::mt19937_64 rng(54);
    std::uniform_real_distribution<double> value(-1.5, 1.5);
    for (int n = 0; n < 200; ++n) {
        std::vector<factor> fs = {{factor_kind::r13, value(rng)}, {factor_kind::l24, value(rng)}, {factor_kind::l34, value(rng)}};
        vec4 want = product_matrix(fs) * ds_origin;
        EXPECT_LT(oracle::point_gap(four(numbers(calc_line(command("ds point", fs)), 4), 0), want), 1e-14);
        std::vector<double> c = numbers(calc_line(command("ds cross", fs)), 5);
        EXPECT_LT(oracle::point_gap(four(c, 1), product_matrix(fs) * (factor_matrix(factor_kind::l34, c[0]) * ds_origin)), 1e-9);
    }
}

TEST(MathRhcalc, BadLinesSayWhy)
{
    struct case_ {
        const char* line;
        const char* answer;
    };
    static constexpr case_ cases[] = {
        {"", "error: empty line"},
        {"ads", "error: missing command after 'ads'"},
        {"hyperbolic point", "error: unknown space 'hyperbolic' (ads or ds)"},
        {"ads walk M:1", "error: unknown ads command 'walk' (point inv matrix cross cone-past cone-future light relation)"},
        {"ads point R13:1", "error: 'R13' is not an AdS factor (R12 R34 L13 L14 L23 L24 M)"},
        {"ds point M:1", "error: 'M' is not a dS factor (R12 R13 R23 L14 L24 L34)"},
        {"ads point M1", "error: factor 'M1' is not NAME:value"},
        {"ads point M:one", "error: 'one' in 'M:one' is not a number"},
        {"ads point M:", "error: '' in 'M:' is not a number"},
        {"ads point M:1e999", "error: '1e999' in 'M:1e999' is not finite"},
        {"ads point L13:800 L14:800", "error: result is not finite (a rapidity too large?)"},
        {"ads relation M:1", "error: relation needs F... | G..."},
        {"ads relation | M:1 | M:2", "error: relation takes one '|'"},
    };
    for (const case_& c : cases) EXPECT_EQ(calc_line(c.line), c.answer) << c.line;
    EXPECT_EQ(calc_line("  ads   point\tM:0  "), "0 0 0 1 0");
    EXPECT_EQ(calc_line("ads cone-past"), calc_line("ads cone-past"));
    EXPECT_EQ(calc_line("ads relation | M:0.5"), "future");
    EXPECT_EQ(calc_line("ads relation M:0.5 |"), "past");
}

// The built binary answers one line per line and goes on after a bad one.
TEST(MathRhcalc, BinaryAnswersLineByLine)
{
    std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe").parent_path() / "rhcalc";
    if (!std::filesystem::exists(exe)) GTEST_SKIP() << exe << " not built";
    const char* lines[] = {"ads point L14:1 R34:0.5", "nonsense", "ds point L14:0.5", "ads cone-past L14:1"};
    std::string input;
    for (const char* l : lines) input += std::string(l) + "\\n";
    std::string cmd = "printf '" + input + "' | '" + exe.string() + "'";
    FILE* out = popen(cmd.c_str(), "r");
    ASSERT_NE(out, nullptr);
    char buf[1024];
    size_t i = 0;
    while (std::fgets(buf, sizeof buf, out)) {
        std::string got(buf);
        ASSERT_FALSE(got.empty());
        EXPECT_EQ(got.back(), '\n');
        got.pop_back();
        ASSERT_LT(i, std::size(lines));
        EXPECT_EQ(got, calc_line(lines[i])) << lines[i];
        ++i;
    }
    EXPECT_EQ(pclose(out), 0);
    EXPECT_EQ(i, std::size(lines));
}
