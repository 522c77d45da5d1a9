// Drives the input backends: reads the configuration and GameControllerDB
// texts, opens evdev, GPIO, hidapi and libusb in that order (so the HID
// paths know which pads evdev already reads), polls them once per tick into
// the hub, and lists devices for --list-inputs.
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>

#include "input.h"
#include "input/term_keys.h"
#include "input_backends.h"

namespace platform {

namespace {

std::unique_ptr<input_context> context;
std::unique_ptr<input::hub> the_hub;
std::uint32_t pad_counter = 0;
std::unique_ptr<input::term_decoder> terminal;
std::int64_t terminal_now_ns = 0;

std::string config_dir(const input_options& o)
{
    if (!o.config_dir.empty()) return o.config_dir;
    // As the settings do (shell/config.h): a relative XDG_CONFIG_HOME is ignored.
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg == '/') return std::string(xdg) + "/relhell";
    if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.config/relhell";
    return ".";
}

// The user's file: `--config FILE` when given (the settings read the same
// one, shell/startup.h), else relhell.conf in the configuration directory.
std::string user_file(const input_options& o)
{
    return o.config_file.empty() ? config_dir(o) + "/relhell.conf" : o.config_file;
}

// 0: absent, 1: read, -1: present but unreadable.
int read_file(const std::string& path, std::string& text)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        return std::ifstream(path).good() ? -1 : 0;
    }
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return in.bad() ? -1 : 1;
}

// Arcade panels: a [gpio] section that binds no menu action gets the menus
// as a pad has them (README, "In the menus"): the stick's directions move
// the cursor, a line bound to fire is also ok, one bound to view also back.
void arcade_menu_moves(input::pin_map& gpio)
{
    using input::action;
    using input::bit;
    const std::uint32_t menu = bit(action::menu_up) | bit(action::menu_down) | bit(action::menu_left) |
                               bit(action::menu_right) | bit(action::menu_ok) | bit(action::menu_back);
    for (const input::gpio_pin& pin : gpio.pins)
        if (pin.actions & menu) return;  // the owner chose the menu lines
    const std::pair<action, action> also[] = {{action::thrust_up, action::menu_up},     {action::thrust_down, action::menu_down},
                                              {action::thrust_left, action::menu_left}, {action::thrust_right, action::menu_right},
                                              {action::fire, action::menu_ok},          {action::view, action::menu_back}};
    for (input::gpio_pin& pin : gpio.pins)
        for (auto [game, menu_key] : also)
            if (pin.actions & bit(game)) pin.actions |= bit(menu_key);
}

bool load(input_context& c, const input_options& o, std::FILE* log)
{
    c.log = log;
    c.use_hid = o.use_hid;
    c.hid_only = o.hid_only;
    c.config = input::default_config();
    c.db.add_builtin();
    std::string dir = config_dir(o), text;
    std::vector<std::string> errors;
    // The shell's configuration file(s), whose [input] [keys] [pad] [gpio]
    // sections are ours: the system's first, then the user's over it.
    for (const std::string& ini : {std::string("/etc/relhell.conf"), user_file(o)}) {
        int got = read_file(ini, text);
        if (got < 0) {
            std::fprintf(log, "relhell: %s: cannot read\n", ini.c_str());
            return false;
        }
        // Malformed lines of the other sections are the shell's to report (shell/config.h).
        auto mapping = [](std::string_view s) { return s == "input" || s == "keys" || s == "pad" || s == "gpio"; };
        if (got > 0) input::apply_config(input::parse_ini(text, ini, errors, mapping), ini, c.config, errors);
    }
    std::string db = dir + "/gamecontrollerdb.txt";
    if (read_file(db, text) > 0) c.db.add_text(text, db, errors);
    if (const char* env = std::getenv("SDL_GAMECONTROLLERCONFIG")) c.db.add_text(env, "SDL_GAMECONTROLLERCONFIG", errors);
    for (const std::string& e : errors) std::fprintf(log, "relhell: %s\n", e.c_str());
    arcade_menu_moves(c.config.gpio);
    // [input] hid narrows what the command line allows.
    if (c.config.hid == input::input_config::hid_mode::off) c.use_hid = false;
    if (c.config.hid == input::input_config::hid_mode::only) c.hid_only = c.use_hid;
    return true;
}

}  // namespace

std::uint32_t next_pad_id(std::uint8_t backend)
{
    return std::uint32_t{backend} << 24 | (++pad_counter & 0xffffff);
}

input::pad_mapping mapping_for(const input_context& c, const input::pad_guid& guid, const input::pad_mapping& fallback)
{
    const input::pad_mapping* m = c.db.find(guid);
    return m ? *m : fallback;
}

bool input_open(const input_options& options, std::FILE* log)
{
    context = std::make_unique<input_context>();
    if (!load(*context, options, log)) return false;
    the_hub = std::make_unique<input::hub>(context->config.map);
    context->hub = the_hub.get();
    evdev_open(*context);
    gpio_open(*context);
    if (context->use_hid) {
        hid_open(*context);
        usb_open(*context);
    }
    return true;
}

input::tick_input input_poll(std::int64_t now_ns)
{
    if (!context) return input::tick_input{};
    evdev_poll(*context);
    gpio_poll(*context);
    if (context->use_hid) {
        hid_poll(*context, now_ns);
        usb_poll(*context, now_ns);
    }
    if (terminal) {
        std::uint32_t held = input::actions_from_keys(terminal->held(now_ns), context->config.map);
        std::uint32_t pressed = input::actions_from_keys(terminal->take_pressed(), context->config.map);
        if (terminal->interrupted()) held |= input::bit(input::action::quit);
        the_hub->digital_actions(terminal_source, held, pressed);
    }
    return the_hub->take();
}

void input_terminal_bytes(const std::uint8_t* bytes, std::size_t size, std::int64_t now_ns)
{
    if (!terminal) terminal = std::make_unique<input::term_decoder>();
    terminal->feed(std::span<const std::uint8_t>(bytes, size), now_ns);
    terminal_now_ns = now_ns;
}

void input_close()
{
    if (!context) return;
    usb_close();
    hid_close();
    gpio_close();
    evdev_close();
    context.reset();
    the_hub.reset();
    terminal.reset();
}

bool input_check(const input_options& options, std::FILE* log)
{
    input_context c;
    return load(c, options, log);
}

int list_inputs(std::FILE* out, const input_options& options)
{
    input_context c;
    load(c, options, stderr);
    std::fprintf(out, "configuration: /etc/relhell.conf, %s, GameControllerDB: %zu mappings (built-in, %s/gamecontrollerdb.txt, "
                      "SDL_GAMECONTROLLERCONFIG)\n",
                 user_file(options).c_str(), c.db.size(), config_dir(options).c_str());
    evdev_list(out, c);
    hid_list(out, c);
    usb_list(out, c);
    gpio_list(out, c);
    std::fprintf(out, "actions: keys");
    for (int k = 0; k < input::ev::key_count; ++k)
        if (c.config.map.keys[k]) {
            std::fprintf(out, " %s=", input::key_name(k).c_str());
            bool first = true;
            for (int a = 0; a < static_cast<int>(input::action::count); ++a)
                if (c.config.map.keys[k] & (1u << a)) {
                    std::fprintf(out, "%s%s", first ? "" : "+", input::action_name(static_cast<input::action>(a)));
                    first = false;
                }
        }
    std::fprintf(out, "\nactions: pad");
    for (int t = 0; t < input::pad_target_count; ++t)
        if (c.config.map.pad[t]) {
            std::fprintf(out, " %s=", input::pad_target_name(t));
            bool first = true;
            for (int a = 0; a < static_cast<int>(input::action::count); ++a)
                if (c.config.map.pad[t] & (1u << a)) {
                    std::fprintf(out, "%s%s", first ? "" : "+", input::action_name(static_cast<input::action>(a)));
                    first = false;
                }
        }
    std::fprintf(out, "\nactions: stick=%s, dead zone %d%%\n", c.config.map.right_stick ? "right" : "left",
                 c.config.map.dead_zone_permille / 10);
    return 0;
}

}  // namespace platform
