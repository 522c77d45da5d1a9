// The INI reader of the configuration file, for every part that reads it
// (the input mapping's sections and the shell's settings): [section],
// key = value, lines starting with ';' or '#' are comments, and so is the
// rest of a line after a space or tab followed by ';' or '#'. Keys and
// sections are case-sensitive; values are trimmed.
#pragma once

#include <functional>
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
// appended to errors, when `reported` is unset or true for the section they
// are in (so each part reports the lines of its own sections, and a line is
// reported once). The lines after a malformed section header, up to the
// next header, are checked but give no entry. Returns the entries that parsed.
std::vector<ini_entry> parse_ini(std::string_view text, std::string_view origin, std::vector<std::string>& errors,
                                 const std::function<bool(std::string_view section)>& reported = {});

// Splits a comma-separated value into trimmed, non-empty items.
std::vector<std::string> split_list(std::string_view value);

}  // namespace input
