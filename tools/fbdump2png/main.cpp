// fbdump2png: converts a raw framebuffer dump into a PNG.
//
//   fbdump2png [options] DUMP OUT.png
//     --width W --height H     visible size in pixels (fb0: virtual_size / xres,yres)
//     --stride BYTES           bytes per row (fb0: /sys/class/graphics/fb0/stride)
//     --format NAME            xrgb8888 | xbgr8888 | rgb565 | bgr565
//     --offset BYTES           start of the picture in the file (e.g. a later page)
// Without --width/--height/--format the geometry comes from DUMP.geometry,
// the sidecar written with every dump the game makes. --stride defaults to
// width * bytes per pixel.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "../../platform/png.h"
#include "../../platform/rawdump.h"

namespace {

void usage(std::FILE* to)
{
    std::fprintf(to,
                 "usage: fbdump2png [--width W --height H --format NAME [--stride BYTES]] [--offset BYTES] DUMP OUT.png\n"
                 "  formats: xrgb8888 xbgr8888 rgb565 bgr565; without a geometry, DUMP.geometry is read\n");
}

bool parse_number(const char* text, long long& out)
{
    char* end = nullptr;
    errno = 0;
    out = std::strtoll(text, &end, 10);
    return errno == 0 && end != text && *end == '\0' && out >= 0;
}

}  // namespace

int main(int argc, char** argv)
{
    long long width = -1, height = -1, stride = -1, offset = 0;
    const char* format_text = nullptr;
    const char* files[2] = {nullptr, nullptr};
    int nfiles = 0;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            usage(stdout);
            return 0;
        }
        long long* target = a == "--width" ? &width : a == "--height" ? &height : a == "--stride" ? &stride : a == "--offset" ? &offset : nullptr;
        if (target || a == "--format") {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "fbdump2png: %s needs a value\n", argv[i]);
                return 2;
            }
            if (!target) {
                format_text = argv[++i];
            } else if (!parse_number(argv[++i], *target)) {
                std::fprintf(stderr, "fbdump2png: %s: '%s' is not a non-negative number\n", a.c_str(), argv[i]);
                return 2;
            }
            continue;
        }
        if (a.size() > 1 && a[0] == '-') {
            std::fprintf(stderr, "fbdump2png: unknown option '%s'\n", argv[i]);
            usage(stderr);
            return 2;
        }
        if (nfiles == 2) {
            std::fprintf(stderr, "fbdump2png: too many file names ('%s')\n", argv[i]);
            return 2;
        }
        files[nfiles++] = argv[i];
    }
    if (nfiles != 2) {
        usage(stderr);
        return 2;
    }
    std::string error;
    platform::dump_geometry g;
    if (width < 0 && height < 0 && !format_text) {
        if (!platform::read_geometry(std::string(files[0]) + ".geometry", g, error)) {
            std::fprintf(stderr, "fbdump2png: %s; give --width, --height and --format\n", error.c_str());
            return 1;
        }
    } else {
        if (width <= 0 || height <= 0 || !format_text) {
            std::fprintf(stderr, "fbdump2png: --width, --height and --format go together\n");
            return 2;
        }
        if (!render::parse_format(format_text, g.format)) {
            std::fprintf(stderr, "fbdump2png: unknown format '%s' (xrgb8888 xbgr8888 rgb565 bgr565)\n", format_text);
            return 2;
        }
        if (width > 16384 || height > 16384) {
            std::fprintf(stderr, "fbdump2png: %lldx%lld is larger than 16384x16384\n", width, height);
            return 2;
        }
        g.width = static_cast<int>(width);
        g.height = static_cast<int>(height);
        g.stride = stride >= 0 ? static_cast<std::size_t>(stride)
                               : static_cast<std::size_t>(width) * static_cast<std::size_t>(render::bytes_per_pixel(g.format));
    }
    if (stride >= 0)
        g.stride = static_cast<std::size_t>(stride);
    render::canvas image;
    if (!platform::read_raw_dump(files[0], g, static_cast<std::size_t>(offset), image, error) ||
        !platform::write_png(files[1], image.view(), error)) {
        std::fprintf(stderr, "fbdump2png: %s\n", error.c_str());
        return 1;
    }
    return 0;
}
