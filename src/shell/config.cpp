// INI parsing and writing, --set, and the configuration search order.
#include "shell/config.h"

namespace shell {
namespace {

constexpr const char* first_section = "\x01";  // differs from every real section name

std::string_view trim(std::string_view s)
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

// Removes a trailing comment that follows whitespace (" ; note", " # note").
std::string_view strip_comment(std::string_view line)
{
    for (std::size_t i = 1; i < line.size(); ++i)
        if ((line[i] == ';' || line[i] == '#') && (line[i - 1] == ' ' || line[i - 1] == '\t'))
            return line.substr(0, i);
    return line;
}

bool valid_name(std::string_view s)
{
    if (s.empty()) return false;
    for (char c : s)
        if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.')) return false;
    return true;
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

// The section a line falls in, and whether its lines are ours to apply.
struct section_state {
    std::string name;
    bool skip = false;
};

// Reads a "[name]" header into `state`; returns "" or the diagnostic.
std::string enter_section(const settings& s, std::string_view line, section_state& state)
{
    std::string_view name = line.back() == ']' ? trim(line.substr(1, line.size() - 2)) : "";
    state.name = std::string(name);
    state.skip = true;
    if (!valid_name(name)) return "bad section header '" + std::string(line) + "'";
    if (is_foreign(name)) return {};
    for (std::size_t i = 0; i < s.size(); ++i)
        if (s.def(i).key.starts_with(state.name + ".")) {
            state.skip = false;
            return {};
        }
    return "unknown section [" + state.name + "]";
}

std::vector<std::string> apply_ini(settings& s, std::string_view text, std::string_view file)
{
    std::vector<std::string> diagnostics;
    section_state section;
    int number = 0;
    while (!text.empty()) {
        auto eol = text.find('\n');
        std::string_view line = trim(text.substr(0, eol));
        text.remove_prefix(eol == std::string_view::npos ? text.size() : eol + 1);
        std::string where = std::string(file) + ":" + std::to_string(++number) + ": ";
        if (line.empty() || line[0] == ';' || line[0] == '#') continue;
        line = trim(strip_comment(line));
        if (line.front() == '[') {
            std::string error = enter_section(s, line, section);
            if (!error.empty()) diagnostics.push_back(where + error);
            continue;
        }
        if (section.skip) continue;  // another part's section, or one already reported
        auto eq = line.find('=');
        if (eq == std::string_view::npos) {
            diagnostics.push_back(where + "expected KEY = VALUE, not '" + std::string(line) + "'");
            continue;
        }
        std::string_view name = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
        std::string key = section.name.empty() ? std::string(name) : section.name + "." + std::string(name);
        std::string error = s.set(key, value);
        if (!error.empty()) diagnostics.push_back(where + error + (s.find(key) ? "; keeping " + s.text(key) : ""));
    }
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
        out += "; " + d.help + " (" + format_value(d, d.min) + ".." + format_value(d, d.max) + ", default " +
               format_value(d, d.default_value) + ")\n";
        out += (s.is_default(d.key) ? ";" : "") + name + " = " + s.text(d.key) + "\n";
    }
    return out;
}

std::string user_config_file(const environment& env)
{
    if (!env.xdg_config_home.empty()) return env.xdg_config_home + "/relhell/relhell.conf";
    if (!env.home.empty()) return env.home + "/.config/relhell/relhell.conf";
    return {};
}

std::string data_dir(const environment& env, std::string_view data_dir_option)
{
    if (!data_dir_option.empty()) return std::string(data_dir_option);
    if (!env.xdg_data_home.empty()) return env.xdg_data_home + "/relhell";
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
