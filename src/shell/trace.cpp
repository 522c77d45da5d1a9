// JSON-lines trace records (see trace.h).
#include "shell/trace.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace shell {
namespace {

// Length of the valid UTF-8 sequence at s[i], or 0 when it is invalid
// (overlong forms, surrogates and code points above U+10FFFF included).
std::size_t utf8_length(std::string_view s, std::size_t i)
{
    auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    unsigned char b = byte(i);
    std::size_t n = b < 0x80 ? 1 : b >= 0xc2 && b <= 0xdf ? 2 : b >= 0xe0 && b <= 0xef ? 3 : b >= 0xf0 && b <= 0xf4 ? 4 : 0;
    if (n == 0 || i + n > s.size()) return 0;
    for (std::size_t k = 1; k < n; ++k)
        if ((byte(i + k) & 0xc0) != 0x80) return 0;
    if (n == 3 && b == 0xe0 && byte(i + 1) < 0xa0) return 0;  // overlong
    if (n == 3 && b == 0xed && byte(i + 1) >= 0xa0) return 0;  // surrogate
    if (n == 4 && b == 0xf0 && byte(i + 1) < 0x90) return 0;  // overlong
    if (n == 4 && b == 0xf4 && byte(i + 1) >= 0x90) return 0;  // above U+10FFFF
    return n;
}

void append_escaped(std::string& out, unsigned char c)
{
    switch (c) {
    case '"': out += "\\\""; return;
    case '\\': out += "\\\\"; return;
    case '\b': out += "\\b"; return;
    case '\f': out += "\\f"; return;
    case '\n': out += "\\n"; return;
    case '\r': out += "\\r"; return;
    case '\t': out += "\\t"; return;
    default: break;
    }
    if (c < 0x20) {
        char text[8];
        std::snprintf(text, sizeof text, "\\u%04x", c);
        out += text;
    } else {
        out += static_cast<char>(c);
    }
}

}  // namespace

std::string json_string(std::string_view s)
{
    std::string out = "\"";
    for (std::size_t i = 0; i < s.size();) {
        std::size_t n = utf8_length(s, i);
        if (n == 0) {
            out += "\\ufffd";
            ++i;
        } else if (n == 1) {
            append_escaped(out, static_cast<unsigned char>(s[i++]));
        } else {
            out.append(s.substr(i, n));
            i += n;
        }
    }
    return out + "\"";
}

std::string json_number(double v)
{
    if (!std::isfinite(v)) return "null";
    char text[32];
    auto [end, ec] = std::to_chars(text, text + sizeof text, v);
    return ec == std::errc() ? std::string(text, end) : std::string("null");
}

std::string trace_line(const trace_record& r)
{
    std::string out = "{\"tick\":" + std::to_string(r.tick) + ",\"game\":" + json_string(r.game);
    out += ",\"ship_pt\":" + json_number(r.ship_pt) + ",\"hp\":" + json_number(r.hp) + ",\"ammo\":" +
           json_number(r.ammo) + ",\"fuel\":" + json_number(r.fuel) + ",\"oxygen\":" + json_number(r.oxygen);
    out += ",\"score\":[";
    for (std::size_t i = 0; i < r.score.size(); ++i) out += (i ? "," : "") + json_number(r.score[i]);
    out += "],\"tile\":" + (r.tile ? json_string(*r.tile) : std::string("null"));
    out += ",\"tile_dist\":" + (r.tile_dist ? std::to_string(*r.tile_dist) : std::string("null"));
    out += ",\"objects\":" + std::to_string(r.objects);
    out += std::string(",\"game_over\":") + (r.game_over ? "true" : "false");
    out += ",\"reason\":" + json_string(r.reason);
    for (const auto& [key, value] : r.extra) out += "," + json_string(key) + ":" + json_number(value);
    return out + "}\n";
}

}  // namespace shell
