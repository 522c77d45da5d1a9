// Console font files through zlib's gzread, which also reads uncompressed files.
#include "font_file.h"

#include <zlib.h>

#include <vector>

namespace platform {

namespace {

// No console font comes near this; a bigger file is not a font.
constexpr std::size_t max_font_bytes = 4 << 20;

}  // namespace

render::font load_font(const std::string& path, std::string& error)
{
    error.clear();
    gzFile file = gzopen(path.c_str(), "rb");
    if (!file) {
        error = path + ": cannot open font file";
        return render::builtin_font();
    }
    std::vector<unsigned char> bytes;
    unsigned char chunk[16384];
    int got;
    while ((got = gzread(file, chunk, sizeof chunk)) > 0 && bytes.size() <= max_font_bytes)
        bytes.insert(bytes.end(), chunk, chunk + got);
    int code = Z_OK;
    const char* message = got < 0 ? gzerror(file, &code) : nullptr;
    const std::string detail = message ? message : "";
    gzclose(file);
    if (got < 0) {
        error = path + ": cannot read font file (" + detail + ")";
        return render::builtin_font();
    }
    if (bytes.size() > max_font_bytes) {
        error = path + ": too large for a console font";
        return render::builtin_font();
    }
    render::font f;
    std::string why;
    if (!render::font::parse_psf(bytes, f, why)) {
        error = path + ": " + why + "; using the built-in font";
        return render::builtin_font();
    }
    return f;
}

}  // namespace platform
