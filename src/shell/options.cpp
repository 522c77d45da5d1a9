// Parsing of the shell's command-line options (see options.h).
#include "shell/options.h"

#include <charconv>
#include <string_view>

namespace shell {
namespace {

template <class T>
bool parse_integer(std::string_view s, T& v)
{
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

struct string_option {
    std::string_view name;
    std::string shell_options::*field;
};

constexpr string_option file_options[] = {
    {"--input", &shell_options::input_file},   {"--trace", &shell_options::trace_file},
    {"--record", &shell_options::record_file}, {"--replay", &shell_options::replay_file},
    {"--data-dir", &shell_options::data_dir},  {"--config", &shell_options::config_file},
};

// Splits "--name=value" into its parts; a bare "--name" keeps value empty.
void split(std::string_view arg, std::string_view& name, std::string_view& value, bool& inline_value)
{
    auto eq = arg.find('=');
    inline_value = arg.starts_with("--") && eq != std::string_view::npos;
    name = inline_value ? arg.substr(0, eq) : arg;
    value = inline_value ? arg.substr(eq + 1) : std::string_view();
}

std::string check(const shell_options& o)
{
    if (!o.game.empty() && o.game != "ads" && o.game != "ds") return "--game: '" + o.game + "' is not ads or ds";
    if (o.headless && o.replay_file.empty() && o.game.empty()) return "--headless needs --game ads|ds (or --replay FILE)";
    if (o.headless && o.replay_file.empty() && o.ticks < 0) return "--headless needs --ticks N";
    if (o.headless && o.kiosk) return "--headless and --kiosk exclude each other";
    return {};
}

}  // namespace

std::string parse_shell_options(int argc, const char* const* argv, shell_options& out)
{
    shell_options o;
    for (int i = 1; i < argc; ++i) {
        std::string_view name, value;
        bool inline_value = false;
        split(argv[i], name, value, inline_value);
        auto take_value = [&]() -> bool {
            if (inline_value) return true;
            if (i + 1 >= argc) return false;
            value = argv[++i];
            return true;
        };
        auto missing = [&] { return std::string(name) + " needs a value"; };
        if (name == "--headless" || name == "--kiosk") {
            if (inline_value) return std::string(name) + " takes no value";
            (name == "--headless" ? o.headless : o.kiosk) = true;
        } else if (name == "--game") {
            if (!take_value()) return missing();
            o.game = std::string(value);
        } else if (name == "--seed") {
            if (!take_value()) return missing();
            if (!parse_integer(value, o.seed)) return "--seed: '" + std::string(value) + "' is not a number 0..2^64-1";
        } else if (name == "--ticks") {
            if (!take_value()) return missing();
            if (!parse_integer(value, o.ticks) || o.ticks < 0)
                return "--ticks: '" + std::string(value) + "' is not a tick count";
        } else if (name == "--set") {
            if (!take_value()) return missing();
            o.sets.emplace_back(value);
        } else {
            bool known = false;
            for (const auto& f : file_options)
                if (name == f.name) {
                    if (!take_value() || value.empty()) return missing();
                    o.*f.field = std::string(value);
                    known = true;
                }
            if (!known) o.rest.emplace_back(argv[i]);
        }
    }
    std::string error = check(o);
    if (error.empty()) out = std::move(o);
    return error;
}

}  // namespace shell
