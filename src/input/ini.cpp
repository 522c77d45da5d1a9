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

// Removes a trailing comment that follows whitespace (" ; note", " # note").
std::string_view strip_comment(std::string_view line)
{
    for (std::size_t i = 1; i < line.size(); ++i)
        if ((line[i] == ';' || line[i] == '#') && (line[i - 1] == ' ' || line[i - 1] == '\t'))
            return line.substr(0, i);
    return line;
}

}  // namespace

std::vector<ini_entry> parse_ini(std::string_view text, std::string_view origin, std::vector<std::string>& errors,
                                 const std::function<bool(std::string_view section)>& reported)
{
    std::vector<ini_entry> out;
    std::string section;
    bool bad_section = false;
    int number = 0;
    auto fail = [&](std::string_view in, const char* why) {
        if (!reported || reported(in)) errors.push_back(std::string(origin) + ":" + std::to_string(number) + ": " + why);
    };
    while (!text.empty()) {
        std::size_t nl = text.find('\n');
        std::string_view line = trim(text.substr(0, nl));
        text.remove_prefix(nl == std::string_view::npos ? text.size() : nl + 1);
        ++number;
        if (line.empty() || line.front() == ';' || line.front() == '#') continue;
        line = trim(strip_comment(line));
        if (line.front() == '[') {
            std::string_view name = line.back() == ']' ? trim(line.substr(1, line.size() - 2)) : line.substr(1);
            bad_section = line.back() != ']' || !plain_name(name);
            if (bad_section) fail(name, "malformed section header");
            section = std::string(name);
            continue;
        }
        auto fail_here = [&](const char* why) { fail(section, why); };
        std::size_t eq = line.find('=');
        if (eq == std::string_view::npos) {
            fail_here("expected key = value");
            continue;
        }
        std::string_view key = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
        if (!plain_name(key)) {
            fail_here("malformed key");
            continue;
        }
        if (value.size() > 512) {
            fail_here("value longer than 512 characters");
            continue;
        }
        if (!bad_section) out.push_back(ini_entry{section, std::string(key), std::string(value), number});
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
