// Parsing and answering the "tile" commands of rhcalc (see calc.h).
#include "tiling/calc.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "math/factor.h"
#include "tiling/anchor.h"
#include "tiling/explore.h"

namespace tiling {

namespace {

// Largest ball radius answered: the ball of radius 12 has 530,000 tiles (about 36 MB).
constexpr int max_ball_radius = 12;
// Largest |g(x,x) + 1| of F(O) for which its tile is named (reached near slice distance 11).
constexpr double max_hyperboloid_error = 1e-6;

struct bad_input {
    std::string reason;
};

std::vector<std::string> words_of(const std::string& line)
{
    std::istringstream in(line);
    std::vector<std::string> words;
    for (std::string w; in >> w;) words.push_back(w);
    return words;
}

long parse_integer(const std::string& word, long lo, long hi, const char* what)
{
    errno = 0;
    char* end = nullptr;
    long v = std::strtol(word.c_str(), &end, 10);
    if (end == word.c_str() || *end != '\0' || errno != 0 || v < lo || v > hi)
        throw bad_input{std::string(what) + " must be an integer " + std::to_string(lo) + ".." + std::to_string(hi) +
                        ", not '" + word + "'"};
    return v;
}

math::factor parse_factor(const std::string& word)
{
    std::size_t colon = word.find(':');
    if (colon == std::string::npos) throw bad_input{"factor '" + word + "' is not NAME:value"};
    auto kind = math::factor_by_name(math::space::ads, word.substr(0, colon));
    if (!kind) throw bad_input{"unknown AdS factor '" + word.substr(0, colon) + "'"};
    std::string value = word.substr(colon + 1);
    errno = 0;
    char* end = nullptr;
    double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || errno != 0 || !std::isfinite(v))
        throw bad_input{"factor '" + word + "' has no finite value"};
    return {*kind, v};
}

bool finite(const math::shift_matrix& a)
{
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            if (!std::isfinite(a.T[i][j])) return false;
    return std::isfinite(a.h.rest);
}

std::string number(double x)
{
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}

std::string ball(tessellation& tiles, const std::vector<std::string>& args)
{
    if (args.size() != 1) throw bad_input{"tile ball takes one radius"};
    auto sizes = ring_sizes(tiles, static_cast<int>(parse_integer(args[0], 0, max_ball_radius, "radius")));
    std::string out;
    for (auto n : sizes) out += (out.empty() ? "" : " ") + std::to_string(n);
    return out;
}

std::string walk(tessellation& tiles, const std::vector<std::string>& args)
{
    std::vector<int> ks;
    for (const std::string& a : args) ks.push_back(static_cast<int>(parse_integer(a, 0, 6, "turn")));
    walker w;
    for (int k : ks) w = step(tiles, w, k);
    return std::to_string(tiles.distance(w.tile)) + " " + tiles.address(w.tile);
}

std::string locate_point(tessellation& tiles, const std::vector<std::string>& args)
{
    std::vector<math::factor> fs;
    for (const std::string& a : args) fs.push_back(parse_factor(a));
    // Every partial product must be finite before the cover composition sees it.
    math::mat4 partial = math::mat4::identity();
    for (const math::factor& f : fs) {
        partial = partial * math::factor_matrix(f.kind, f.value);
        if (!finite(math::shift_matrix{partial, {}})) throw bad_input{"the point is too far out to be represented"};
    }
    math::shift_matrix f = math::product_lift(fs);
    if (!finite(f)) throw bad_input{"the point is too far out to be represented"};
    // Far out, x4^2 - x1^2 - x2^2 = 1 + ... is a difference of huge squares and the point is
    // known only as a direction: there is no tile to name for it.
    math::vec4 x = f.T.column(3);
    double off = std::fabs(math::inner(math::ads_signature, x, x) + 1);
    if (!(off < max_hyperboloid_error))
        throw bad_input{"F(O) is too far out to locate (g(x,x) is off -1 by " + number(off) + ")"};
    anchored a = locate(tiles, f);
    if (!finite(a.at)) throw bad_input{"the point is too far out to be represented"};
    std::string out = std::to_string(tiles.distance(a.tile)) + " " + tiles.address(a.tile);
    for (int i = 0; i < 4; ++i) out += " " + number(a.at.T[i][3]);
    return out + " " + number(a.at.h.value());
}

}  // namespace

bool calculator::handles(const std::string& line)
{
    std::vector<std::string> words = words_of(line);
    return !words.empty() && words[0] == "tile";
}

std::string calculator::run(const std::string& line)
{
    std::vector<std::string> words = words_of(line);
    if (words.size() < 2 || words[0] != "tile") return "error: expected 'tile ball|walk|locate ...'";
    std::vector<std::string> args(words.begin() + 2, words.end());
    try {
        if (words[1] == "ball") return ball(tiles_, args);
        if (words[1] == "walk") return walk(tiles_, args);
        if (words[1] == "locate") return locate_point(tiles_, args);
        return "error: unknown tile command '" + words[1] + "'";
    } catch (const bad_input& e) {
        return "error: tile " + words[1] + ": " + e.reason;
    }
}

}  // namespace tiling
