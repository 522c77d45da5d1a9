// A small INI reader: [section], key = value, ';' or '#' comments. Keys and
// sections are case-sensitive; values are trimmed.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace input {

struct ini_entry {
    std::string section;
    std::string key;
    std::string value;
    int line = 0;
};

// Parses text. Malformed lines are skipped with "origin:line: reason"
// appended to errors; returns the entries that parsed.
std::vector<ini_entry> parse_ini(std::string_view text, std::string_view origin, std::vector<std::string>& errors);

// Splits a comma-separated value into trimmed, non-empty items.
std::vector<std::string> split_list(std::string_view value);

}  // namespace input
