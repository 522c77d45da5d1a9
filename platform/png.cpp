// PNG writing and reading through libpng's simplified API (png_image), which
// reports errors as a message instead of a longjmp through C++ frames.
#include "png.h"

#include <png.h>

#include <cstdint>
#include <cstring>
#include <vector>

namespace platform {

namespace {

// Largest side accepted when reading, so a corrupt header cannot ask for
// gigabytes (4x the largest screen the game drives).
constexpr png_uint_32 max_side = 16384;

std::string describe(const std::string& path, const char* what, const char* detail)
{
    std::string line = path + ": " + what;
    if (detail && *detail)
        line += std::string(" (") + detail + ")";
    return line;
}

}  // namespace

bool write_png(const std::string& path, const render::image_view& image, std::string& error)
{
    if (!image.pixels || image.width <= 0 || image.height <= 0 || image.stride < image.width) {
        error = describe(path, "cannot write PNG: empty or malformed image", nullptr);
        return false;
    }
    const std::size_t w = static_cast<std::size_t>(image.width);
    std::vector<std::uint8_t> rgb(w * 3 * static_cast<std::size_t>(image.height));
    for (int y = 0; y < image.height; ++y) {
        const std::uint32_t* s = image.row(y);
        std::uint8_t* d = rgb.data() + static_cast<std::size_t>(y) * w * 3;
        for (std::size_t x = 0; x < w; ++x) {
            d[3 * x + 0] = static_cast<std::uint8_t>(s[x] >> 16);
            d[3 * x + 1] = static_cast<std::uint8_t>(s[x] >> 8);
            d[3 * x + 2] = static_cast<std::uint8_t>(s[x]);
        }
    }
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    png.width = static_cast<png_uint_32>(image.width);
    png.height = static_cast<png_uint_32>(image.height);
    png.format = PNG_FORMAT_RGB;
    if (!png_image_write_to_file(&png, path.c_str(), 0, rgb.data(), static_cast<png_int_32>(w * 3), nullptr)) {
        error = describe(path, "cannot write PNG", png.message);
        png_image_free(&png);
        return false;
    }
    return true;
}

bool read_png(const std::string& path, render::canvas& out, std::string& error)
{
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&png, path.c_str())) {
        error = describe(path, "cannot read PNG", png.message);
        png_image_free(&png);
        return false;
    }
    if (png.width == 0 || png.height == 0 || png.width > max_side || png.height > max_side) {
        error = describe(path, "PNG size out of range", nullptr);
        png_image_free(&png);
        return false;
    }
    png.format = PNG_FORMAT_RGB;
    std::vector<std::uint8_t> rgb(PNG_IMAGE_SIZE(png));
    if (!png_image_finish_read(&png, nullptr, rgb.data(), 0, nullptr)) {
        error = describe(path, "corrupt PNG", png.message);
        png_image_free(&png);
        return false;
    }
    const int w = static_cast<int>(png.width), h = static_cast<int>(png.height);
    render::canvas image(w, h);
    for (int y = 0; y < h; ++y) {
        const std::uint8_t* s = rgb.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w) * 3;
        std::uint32_t* d = image.row(y);
        for (int x = 0; x < w; ++x)
            d[x] = (std::uint32_t{s[3 * x]} << 16) | (std::uint32_t{s[3 * x + 1]} << 8) | s[3 * x + 2];
    }
    out = std::move(image);
    return true;
}

}  // namespace platform
