// Raw dumps and their sidecar, through stdio; sizes are checked before reading.
#include "rawdump.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

namespace platform {

namespace {

constexpr int max_side = 16384;

struct closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
};

// Converts and writes the image a band of rows at a time: a frame-sized
// conversion buffer would be fresh memory on every dump, and faulting its
// pages in costs more than the conversion. Bands start on multiples of 4
// rows, so the ordered dither (which reads y & 3) gives the same bytes as one
// whole-frame conversion.
bool write_converted(std::FILE* f, const render::image_view& image, render::pixel_format format, bool dither,
                     std::size_t stride)
{
    constexpr int band_rows = 16;
    std::vector<std::uint8_t> band(stride * band_rows);
    for (int y = 0; y < image.height; y += band_rows) {
        const int rows = std::min(band_rows, image.height - y);
        const render::image_view part{image.row(y), image.width, rows, image.stride};
        render::convert(part, format, band.data(), stride, dither);
        const std::size_t bytes = stride * static_cast<std::size_t>(rows);
        if (std::fwrite(band.data(), 1, bytes, f) != bytes) return false;
    }
    return true;
}

}  // namespace

bool write_raw_dump(const std::string& path, const render::image_view& image, render::pixel_format format, bool dither,
                    std::string& error)
{
    const std::size_t stride = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(render::bytes_per_pixel(format));
    std::FILE* f = std::fopen(path.c_str(), "wb");
    const bool written = f && write_converted(f, image, format, dither, stride);
    if (!f || std::fclose(f) != 0 || !written) {
        error = path + ": cannot write dump (" + std::strerror(errno) + ")";
        return false;
    }
    const std::string sidecar = path + ".geometry";
    std::FILE* g = std::fopen(sidecar.c_str(), "w");
    if (!g || std::fprintf(g, "fbdump width=%d height=%d stride=%zu format=%s\n", image.width, image.height, stride,
                           render::format_name(format)) < 0 ||
        std::fclose(g) != 0) {
        error = sidecar + ": cannot write dump geometry (" + std::strerror(errno) + ")";
        return false;
    }
    return true;
}

bool read_geometry(const std::string& sidecar, dump_geometry& out, std::string& error)
{
    std::FILE* f = std::fopen(sidecar.c_str(), "r");
    if (!f) {
        error = sidecar + ": cannot open dump geometry (" + std::strerror(errno) + ")";
        return false;
    }
    char line[256] = {};
    const bool got = std::fgets(line, sizeof line, f) != nullptr;
    std::fclose(f);
    int width = 0, height = 0;
    std::size_t stride = 0;
    char name[32] = {};
    render::pixel_format format;
    if (!got || std::sscanf(line, "fbdump width=%d height=%d stride=%zu format=%31s", &width, &height, &stride, name) != 4 ||
        !render::parse_format(name, format)) {
        error = sidecar + ": not a dump geometry line (want 'fbdump width=W height=H stride=BYTES format=NAME')";
        return false;
    }
    out = {width, height, stride, format};
    return true;
}

bool read_raw_dump(const std::string& path, const dump_geometry& g, std::size_t offset, render::canvas& out, std::string& error)
{
    const std::size_t row_bytes = static_cast<std::size_t>(g.width) * static_cast<std::size_t>(render::bytes_per_pixel(g.format));
    if (g.width <= 0 || g.height <= 0 || g.width > max_side || g.height > max_side || g.stride < row_bytes) {
        error = path + ": bad geometry " + std::to_string(g.width) + "x" + std::to_string(g.height) + " stride " +
                std::to_string(g.stride) + " (stride must be at least width * bytes per pixel)";
        return false;
    }
    std::unique_ptr<std::FILE, closer> f(std::fopen(path.c_str(), "rb"));
    if (!f) {
        error = path + ": cannot open dump (" + std::strerror(errno) + ")";
        return false;
    }
    const std::size_t need = g.stride * static_cast<std::size_t>(g.height - 1) + row_bytes;
    std::vector<std::uint8_t> bytes(need);
    if (std::fseek(f.get(), static_cast<long>(offset), SEEK_SET) != 0 || std::fread(bytes.data(), 1, need, f.get()) != need) {
        error = path + ": dump too short for " + std::to_string(g.width) + "x" + std::to_string(g.height) + " " +
                render::format_name(g.format) + " with stride " + std::to_string(g.stride) + " at offset " +
                std::to_string(offset);
        return false;
    }
    render::canvas image(g.width, g.height);
    render::unpack(bytes.data(), g.stride, g.format, image.view());
    out = std::move(image);
    return true;
}

}  // namespace platform
