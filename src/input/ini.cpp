// INI reader for the configuration file.
#include "input/ini.h"

namespace input {

namespace {

std::string_view trim(std::string_view s)
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

bool plain_name(std::string_view s)
{
    if (s.empty() || s.size() > 64) return false;
    for (char c : s) {
        bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                  c == '.' || c == '-';
        if (!ok) return false;
    }
    return true;
}

}  // namespace

std::vector<ini_entry> parse_ini(std::string_view text, std::string_view origin, std::vector<std::string>& errors)
{
    std::vector<ini_entry> out;
    std::string section;
    int number = 0;
    auto fail = [&](const char* why) { errors.push_back(std::string(origin) + ":" + std::to_string(number) + ": " + why); };
    while (!text.empty()) {
        std::size_t nl = text.find('\n');
        std::string_view line = trim(text.substr(0, nl));
        text.remove_prefix(nl == std::string_view::npos ? text.size() : nl + 1);
        ++number;
        if (line.empty() || line.front() == ';' || line.front() == '#') continue;
        if (line.front() == '[') {
            if (line.back() != ']' || !plain_name(trim(line.substr(1, line.size() - 2)))) {
                fail("malformed section header");
                continue;
            }
            section = std::string(trim(line.substr(1, line.size() - 2)));
            continue;
        }
        std::size_t eq = line.find('=');
        if (eq == std::string_view::npos) {
            fail("expected key = value");
            continue;
        }
        std::string_view key = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
        if (!plain_name(key)) {
            fail("malformed key");
            continue;
        }
        if (value.size() > 512) {
            fail("value longer than 512 characters");
            continue;
        }
        out.push_back(ini_entry{section, std::string(key), std::string(value), number});
    }
    return out;
}

std::vector<std::string> split_list(std::string_view value)
{
    std::vector<std::string> items;
    while (!value.empty()) {
        std::size_t comma = value.find(',');
        std::string_view item = trim(value.substr(0, comma));
        value.remove_prefix(comma == std::string_view::npos ? value.size() : comma + 1);
        if (!item.empty()) items.emplace_back(item);
    }
    return items;
}

}  // namespace input
