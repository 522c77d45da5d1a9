// Command-line parsing for build/relhell: one table row per option.
#include "options.h"

#include <charconv>
#include <cstring>
#include <string>
#include <string_view>

namespace platform {
namespace {

template <typename T>
bool parse_number(std::string_view text, T lo, T hi, T& out)
{
    T v{};
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc{} || end != text.data() + text.size() || v < lo || v > hi)
        return false;
    out = v;
    return true;
}

bool parse_output(std::string_view v, output_kind& out)
{
    static constexpr std::pair<std::string_view, output_kind> names[] = {
        {"auto", output_kind::automatic}, {"fb", output_kind::fb},   {"drm", output_kind::drm},
        {"term", output_kind::term},      {"png", output_kind::png}, {"raw", output_kind::raw},
        {"null", output_kind::null}};
    for (auto& [name, kind] : names)
        if (v == name) {
            out = kind;
            return true;
        }
    return false;
}


bool parse_size(std::string_view v, int& w, int& h)
{
    auto x = v.find('x');
    return x != std::string_view::npos && parse_number(v.substr(0, x), 1, 16384, w) &&
           parse_number(v.substr(x + 1), 1, 16384, h);
}

// Applies one option that takes a value; false when the value is bad.
bool apply_valued(std::string_view name, std::string_view v, options& o)
{
    if (name == "--output")
        return parse_output(v, o.output);
    if (name == "--fb")
        return o.fb_device = v, !v.empty();
    if (name == "--drm")
        return o.drm_device = v, !v.empty();
    if (name == "--rotate")
        return o.rotate_given = true, parse_rotation(v, o.rotate);
    if (name == "--frames")
        return parse_number<long long>(v, 0, 1LL << 40, o.frames);
    if (name == "--seed")
        return parse_number<std::uint32_t>(v, 0, 0xffffffffu, o.seed);
    if (name == "--size")
        return parse_size(v, o.width, o.height);
    if (name == "--dump-dir")
        return o.dump_dir = v, o.dump_given = true, !v.empty();
    if (name == "--dump-every")
        return parse_number(v, 1, 1 << 30, o.dump_every);
    if (name == "--raw-format")
        return render::parse_format(std::string(v).c_str(), o.raw_format);
    if (name == "--fps")
        return parse_number(v, 1, 1000, o.fps);
    if (name == "--colors") {
        o.colors_given = true;
        o.colors = v == "256" ? term::color_mode::palette256 : term::color_mode::truecolor;
        return v == "256" || v == "24";
    }
    return false;
}

constexpr std::string_view valued[] = {"--output", "--fb",        "--drm",        "--rotate",
                                       "--frames", "--seed",      "--size",       "--dump-dir",
                                       "--dump-every", "--raw-format", "--fps",   "--colors"};

}  // namespace

bool parse_options(int argc, const char* const* argv, options& o, std::string& error)
{
    for (int i = 1; i < argc; ++i) {
        std::string_view arg = argv[i];
        std::string_view value;
        bool has_value = false;
        if (auto eq = arg.find('='); arg.starts_with("--") && eq != std::string_view::npos) {
            value = arg.substr(eq + 1);
            arg = arg.substr(0, eq);
            has_value = true;
        }
        bool takes_value = false;
        for (std::string_view v : valued)
            takes_value = takes_value || v == arg;
        if (takes_value) {
            if (!has_value) {
                if (i + 1 >= argc) {
                    error = "option " + std::string(arg) + " needs a value";
                    return false;
                }
                value = argv[++i];
            }
            if (!apply_valued(arg, value, o)) {
                error = "option " + std::string(arg) + ": bad value '" + std::string(value) + "'";
                return false;
            }
            continue;
        }
        if (has_value) {
            error = "option " + std::string(arg) + " takes no value";
            return false;
        }
        if (arg == "--help")
            o.help = true;
        else if (arg == "--version")
            o.version = true;
        else if (arg == "--no-dither")
            o.dither = false;
        else if (arg == "--no-vsync")
            o.vsync = false;
        else if (arg == "--no-console")
            o.console = false;
        else if (arg == "--legacy-keys")
            o.kitty_keys = false;
        else if (arg == "--hash")
            o.print_hashes = true;
        else {
            error = "unknown option '" + std::string(arg) + "'";
            return false;
        }
    }
    return true;
}

const char* usage_text()
{
    return "usage: relhell [options]\n"
           "output (default: fb on a VT with a usable /dev/fb0, else term on a terminal, else png):\n"
           "  --output auto|fb|drm|term|png|raw|null\n"
           "  --fb DEV            framebuffer device (default /dev/fb0)\n"
           "  --drm DEV           DRM card (default /dev/dri/card0)\n"
           "  --rotate 0|90|180|270  clockwise screen rotation (vertical cabinets)\n"
           "  --no-dither         no ordered dithering on 16-bit screens\n"
           "  --no-vsync          frame timer instead of FBIO_WAITFORVSYNC\n"
           "  --no-console        leave the VT alone (no graphics mode, keyboard stays on)\n"
           "  --legacy-keys       terminal: do not ask for the kitty keyboard protocol (key releases)\n"
           "  --colors 24|256     terminal colours (default: from COLORTERM)\n"
           "  --fps N             frame rate of the terminal and dumps (default 30 / 60)\n"
           "headless and test runs:\n"
           "  --size WxH          picture size for png/raw/null (default 640x480)\n"
           "  --dump-dir DIR      where png/raw frames go (default relhell-frames); with fb/drm,\n"
           "                      the screen memory after each kept frame, as raw bytes\n"
           "  --dump-every N      keep every Nth frame (default 1)\n"
           "  --raw-format F      xrgb8888|xbgr8888|rgb565|bgr565 (default xrgb8888)\n"
           "  --frames N          stop after N frames; one tick per frame (reproducible)\n"
           "  --seed S            scene seed (default 1)\n"
           "  --hash              print 'frame N hash H' for every frame\n"
           "  --version, --help\n";
}

}  // namespace platform

bool platform::parse_rotation(std::string_view v, render::rotation& out)
{
    if (v == "0")
        out = render::rotation::r0;
    else if (v == "90")
        out = render::rotation::r90;
    else if (v == "180")
        out = render::rotation::r180;
    else if (v == "270")
        out = render::rotation::r270;
    else
        return false;
    return true;
}
