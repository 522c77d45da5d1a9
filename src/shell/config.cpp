// INI parsing and writing, --set, and the configuration search order.
#include "shell/config.h"

#include <algorithm>

#include "input/ini.h"

namespace shell {
namespace {

constexpr const char* first_section = "\x01";  // differs from every real section name

std::string_view trim(std::string_view s)
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

// The line number of a diagnostic "FILE:LINE: ...", for keeping them in file order.
long line_of(std::string_view message, std::string_view file)
{
    message.remove_prefix(std::min(message.size(), file.size() + 1));
    long n = 0;
    for (char c : message) {
        if (c < '0' || c > '9') break;
        n = n * 10 + (c - '0');
    }
    return n;
}

std::string section_of(std::string_view key)
{
    auto dot = key.find('.');
    return std::string(key.substr(0, dot == std::string_view::npos ? 0 : dot));
}

bool is_foreign(std::string_view name)
{
    for (auto f : foreign_sections)
        if (name == f) return true;
    return false;
}

std::string parent_of(const std::string& path)
{
    auto slash = path.find_last_of('/');
    return slash == std::string::npos ? std::string(".") : path.substr(0, slash == 0 ? 1 : slash);
}

}  // namespace

// Whether the settings have keys in this section ("" : dotted keys at the top).
bool known_section(const settings& s, const std::string& name)
{
    if (name.empty()) return true;
    for (std::size_t i = 0; i < s.size(); ++i)
        if (s.def(i).key.starts_with(name + ".")) return true;
    return false;
}

// The file is read by the input layer's INI reader (input/ini.h), which
// also serves the mapping's sections: one grammar for the whole file. Its
// malformed lines are reported here unless they are in a foreign section
// (the input layer reports those).
std::vector<std::string> apply_ini(settings& s, std::string_view text, std::string_view file)
{
    std::vector<std::string> diagnostics;
    auto ours = [](std::string_view section) { return !is_foreign(section); };
    std::vector<input::ini_entry> entries = input::parse_ini(text, file, diagnostics, ours);
    std::string section = first_section;
    bool skip = false;
    for (const input::ini_entry& e : entries) {
        std::string where = std::string(file) + ":" + std::to_string(e.line) + ": ";
        if (e.section != section) {
            section = e.section;
            skip = is_foreign(section) || !known_section(s, section);
            if (!is_foreign(section) && skip) diagnostics.push_back(where + "unknown section [" + section + "]");
        }
        if (skip) continue;  // another part's section, or one already reported
        std::string key = section.empty() ? e.key : section + "." + e.key;
        std::string error = s.set(key, e.value);
        if (!error.empty()) {
            std::string kept = s.find(key) ? s.text(key) : "";
            diagnostics.push_back(where + error + (s.find(key) ? "; keeping " + (kept.empty() ? "''" : kept) : ""));
        }
    }
    std::stable_sort(diagnostics.begin(), diagnostics.end(), [&](const std::string& a, const std::string& b) {
        return line_of(a, file) < line_of(b, file);
    });
    return diagnostics;
}

std::string foreign_text(std::string_view text)
{
    std::string out;
    bool keep = false;
    while (!text.empty()) {
        auto eol = text.find('\n');
        std::string_view raw = text.substr(0, eol), line = trim(raw);
        text.remove_prefix(eol == std::string_view::npos ? text.size() : eol + 1);
        if (!line.empty() && line.front() == '[') {
            std::string_view name = line.back() == ']' ? trim(line.substr(1, line.size() - 2)) : "";
            keep = is_foreign(name);
        }
        if (keep) out += std::string(raw) + "\n";
    }
    return out;
}

std::string apply_override(settings& s, std::string_view assignment)
{
    std::string prefix = "--set " + std::string(assignment) + ": ";
    auto eq = assignment.find('=');
    if (eq == std::string_view::npos) return prefix + "expected KEY=VALUE";
    std::string error = s.set(trim(assignment.substr(0, eq)), trim(assignment.substr(eq + 1)));
    return error.empty() ? error : prefix + error;
}

std::string format_ini(const settings& s)
{
    std::string out = "; Relative Hell for framebuffers: configuration.\n"
                      "; Lines starting with ';' are comments; remove the ';' to change a value.\n";
    std::string section = first_section;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const setting_def& d = s.def(i);
        std::string sec = section_of(d.key), name = d.key.substr(sec.empty() ? 0 : sec.size() + 1);
        if (sec != section) {
            out += "\n[" + sec + "]\n";
            section = sec;
        }
        if (d.type == setting_type::path)
            out += "; " + d.help + " (a " + d.suffix + " file name, default " +
                   (d.default_text.empty() ? "none" : d.default_text) + ")\n";
        else
            out += "; " + d.help + " (" + format_value(d, d.min) + ".." + format_value(d, d.max) + ", default " +
                   format_value(d, d.default_value) + ")\n";
        out += (s.is_default(d.key) ? ";" : "") + name + " = " + s.text(d.key) + "\n";
    }
    return out;
}

// The XDG Base Directory rule: a relative path in XDG_CONFIG_HOME or
// XDG_DATA_HOME is invalid, and the default under HOME applies.
static bool absolute(const std::string& path) { return !path.empty() && path.front() == '/'; }

std::string user_config_file(const environment& env)
{
    if (absolute(env.xdg_config_home)) return env.xdg_config_home + "/relhell/relhell.conf";
    if (!env.home.empty()) return env.home + "/.config/relhell/relhell.conf";
    return {};
}

std::string data_dir(const environment& env, std::string_view data_dir_option)
{
    if (!data_dir_option.empty()) return std::string(data_dir_option);
    if (absolute(env.xdg_data_home)) return env.xdg_data_home + "/relhell";
    if (!env.home.empty()) return env.home + "/.local/share/relhell";
    return {};
}

std::vector<std::string> load_config(host::file_store& files, const std::vector<std::string>& paths, settings& s)
{
    std::vector<std::string> diagnostics;
    for (const auto& path : paths) {
        if (path.empty()) continue;
        host::read_result r = files.read(path);
        if (r.status == host::read_status::missing) continue;
        if (r.status == host::read_status::failed) {
            diagnostics.push_back(r.error);
            continue;
        }
        auto more = apply_ini(s, r.data, path);
        diagnostics.insert(diagnostics.end(), more.begin(), more.end());
    }
    return diagnostics;
}

std::string save_config(host::file_store& files, const std::string& path, const settings& s)
{
    host::read_result old = files.read(path);
    if (old.status == host::read_status::failed) return old.error;  // never overwrite what could not be read
    std::string kept = old.status == host::read_status::ok ? foreign_text(old.data) : std::string();
    std::string error = files.make_dirs(parent_of(path));
    return error.empty() ? files.write_atomic(path, format_ini(s) + (kept.empty() ? "" : "\n" + kept)) : error;
}

}  // namespace shell
