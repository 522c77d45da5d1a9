// The configuration file (INI) and the command line's --set KEY=VALUE, and
// where the files live: /etc/relhell.conf, then the user's file under the
// XDG configuration directory, then the command line, each overriding the
// one before. A bad line is reported as "FILE:LINE: reason" and skipped,
// so the setting keeps its previous (default) value and the game starts.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "host/files.h"
#include "shell/settings.h"

namespace shell {

// Sections of the same file that other parts read (the input mapping, see
// src/input/action_map.h): skipped here, and kept when the file is saved.
inline constexpr std::string_view foreign_sections[] = {"input", "keys", "pad", "gpio"};

// Applies an INI text: "[section]" headers prefix the keys that follow
// ("[ads]" then "simspeed = 0.5" sets ads.simspeed; a dotted key before any
// section is used as it is); lines starting with ';' or '#' are comments, as
// is the rest of a line after " ;" or " #". A section that is neither ours
// nor foreign is reported once and its lines skipped. Returns the
// diagnostics.
std::vector<std::string> apply_ini(settings& s, std::string_view text, std::string_view file);

// Applies one "KEY=VALUE" from --set. Returns "" or "--set ARG: reason".
std::string apply_override(settings& s, std::string_view assignment);

// The file text that saves `s`: every setting with its help, range and
// default as a comment; changed ones as live lines, default ones commented
// out (so the file documents every key and changes nothing by itself).
std::string format_ini(const settings& s);

// The environment the paths derive from (filled from getenv by main).
struct environment {
    std::string home;             // $HOME
    std::string xdg_config_home;  // $XDG_CONFIG_HOME, may be empty
    std::string xdg_data_home;    // $XDG_DATA_HOME, may be empty
};

inline constexpr const char* system_config_file = "/etc/relhell.conf";

// $XDG_CONFIG_HOME/relhell/relhell.conf, else ~/.config/relhell/relhell.conf
// ("" when neither variable is set).
std::string user_config_file(const environment& env);
// --data-dir when given, else $XDG_DATA_HOME/relhell, else
// ~/.local/share/relhell ("" when none is known).
std::string data_dir(const environment& env, std::string_view data_dir_option);

// Reads the files in order (a missing file is not an error) and applies
// them. Returns every diagnostic.
std::vector<std::string> load_config(host::file_store& files, const std::vector<std::string>& paths, settings& s);

// The foreign sections of an INI text, verbatim (headers, lines, comments).
std::string foreign_text(std::string_view text);

// Writes format_ini(s) to `path` atomically, creating its directory, and
// keeps the foreign sections the file held. Returns "" or the error.
std::string save_config(host::file_store& files, const std::string& path, const settings& s);

}  // namespace shell
