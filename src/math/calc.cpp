// Parsing and evaluation of rhcalc command lines.
#include "math/calc.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <vector>

#include "math/crossing.h"
#include "math/ds.h"
#include "math/factor.h"

namespace math {

namespace {

// A bad line: its message becomes "error: <message>".
struct bad_line : std::runtime_error {
    using std::runtime_error::runtime_error;
};

std::vector<std::string_view> split_words(std::string_view line)
{
    std::vector<std::string_view> words;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
        size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
        if (i > start) words.push_back(line.substr(start, i - start));
    }
    return words;
}

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

double parse_number(std::string_view text, std::string_view word)
{
    std::string s(text);
    char* end = nullptr;
    double v = s.empty() ? 0 : std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size()) throw bad_line(quoted(text) + " in " + quoted(word) + " is not a number");
    if (!std::isfinite(v)) throw bad_line(quoted(text) + " in " + quoted(word) + " is not finite");
    return v;
}

factor parse_factor(space where, std::string_view word)
{
    size_t colon = word.find(':');
    if (colon == std::string_view::npos) throw bad_line("factor " + quoted(word) + " is not NAME:value");
    std::string_view name = word.substr(0, colon);
    std::optional<factor_kind> kind = factor_by_name(where, name);
    if (!kind) {
        throw bad_line(quoted(name) + (where == space::ads ? " is not an AdS factor (R12 R34 L13 L14 L23 L24 M)"
                                                          : " is not a dS factor (R12 R13 R23 L14 L24 L34)"));
    }
    return {*kind, parse_number(word.substr(colon + 1), word)};
}

std::vector<factor> parse_factors(space where, const std::vector<std::string_view>& words, size_t from, size_t to)
{
    std::vector<factor> fs;
    for (size_t i = from; i < to; ++i) fs.push_back(parse_factor(where, words[i]));
    return fs;
}

// Numbers with 17 significant digits; -0 prints as 0.
class answer {
public:
    answer& operator<<(double v)
    {
        if (!std::isfinite(v)) throw bad_line("result is not finite (a rapidity too large?)");
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.17g", v == 0 ? 0.0 : v);
        if (!text.empty()) text += ' ';
        text += buf;
        return *this;
    }
    answer& operator<<(const vec4& x)
    {
        for (int i = 0; i < 4; ++i) *this << x[i];
        return *this;
    }
    answer& operator<<(const shift_point& p) { return *this << p.y << p.h.value(); }
    std::string text;
};

void require_finite(const shift_matrix& a)
{
    bool ok = std::isfinite(a.h.rest);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) ok = ok && std::isfinite(a.T[i][j]);
    if (!ok) throw bad_line("result is not finite (a rapidity too large?)");
}

std::string ads_crossing_answer(const std::optional<crossing>& c)
{
    if (!c) return "none";
    return (answer() << c->t.value() << c->event).text;
}

std::string ads_relation(const std::vector<std::string_view>& words)
{
    size_t bar = words.size();
    for (size_t i = 2; i < words.size(); ++i)
        if (words[i] == "|") {
            if (bar != words.size()) throw bad_line("relation takes one '|'");
            bar = i;
        }
    if (bar == words.size()) throw bad_line("relation needs F... | G...");
    shift_matrix f = product_lift(parse_factors(space::ads, words, 2, bar));
    shift_matrix g = product_lift(parse_factors(space::ads, words, bar + 1, words.size()));
    require_finite(f);
    require_finite(g);
    switch (relation(apply(inverse(f), apply(g, shift_point{})))) {
    case causal::past: return "past";
    case causal::future: return "future";
    default: return "elsewhere";
    }
}

std::string ads_command(std::string_view cmd, const std::vector<std::string_view>& words)
{
    if (cmd == "relation") return ads_relation(words);
    std::vector<factor> fs = parse_factors(space::ads, words, 2, words.size());
    shift_matrix a = product_lift(fs);
    require_finite(a);
    if (cmd == "point") return (answer() << apply(a, shift_point{})).text;
    if (cmd == "inv") return (answer() << apply(inverse(a), shift_point{})).text;
    if (cmd == "matrix") {
        answer out;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) out << a.T[i][j];
        return (out << a.h.value()).text;
    }
    if (cmd == "cross") return ads_crossing_answer(present_crossing(a));
    if (cmd == "cone-past") return ads_crossing_answer(cone_crossing(a, cone::past));
    if (cmd == "cone-future") return ads_crossing_answer(cone_crossing(a, cone::future));
    if (cmd == "light") return ads_crossing_answer(light_crossing(a));
    throw bad_line("unknown ads command " + quoted(cmd) +
                   " (point inv matrix cross cone-past cone-future light relation)");
}

std::string ds_crossing_answer(const std::optional<ds_crossing>& c)
{
    if (!c) return "none";
    return (answer() << c->t << c->event).text;
}

std::string ds_command(std::string_view cmd, const std::vector<std::string_view>& words)
{
    mat4 a = product_matrix(parse_factors(space::ds, words, 2, words.size()));
    if (cmd == "point") return (answer() << a * ds_origin).text;
    if (cmd == "cross") return ds_crossing_answer(ds_slice_crossing(a));
    if (cmd == "cone-past") return ds_crossing_answer(ds_cone_crossing(a, ds_cone::past));
    if (cmd == "cone-future") return ds_crossing_answer(ds_cone_crossing(a, ds_cone::future));
    throw bad_line("unknown ds command " + quoted(cmd) + " (point cross cone-past cone-future)");
}

}  // namespace

std::string calc_line(std::string_view line)
{
    std::vector<std::string_view> words = split_words(line);
    try {
        if (words.empty()) throw bad_line("empty line");
        if (words.size() < 2) throw bad_line("missing command after " + quoted(words[0]));
        if (words[0] == "ads") return ads_command(words[1], words);
        if (words[0] == "ds") return ds_command(words[1], words);
        throw bad_line("unknown space " + quoted(words[0]) + " (ads or ds)");
    } catch (const bad_line& e) {
        return std::string("error: ") + e.what();
    }
}

}  // namespace math
