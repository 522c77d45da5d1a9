// Animated GIF export through giflib (EGif*): a fixed palette, ordered dithering, and per-frame
// delays in a graphics control block; the file is looped forever (NETSCAPE2.0 block).
#include "gif_export.h"

#include <fcntl.h>
#include <gif_lib.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace platform {

namespace {

constexpr int red_levels = 6, green_levels = 7, blue_levels = 6;
constexpr int cube = red_levels * green_levels * blue_levels;  // 252

int level_value(int level, int levels) { return (level * 255 + (levels - 1) / 2) / (levels - 1); }

// The 8x8 Bayer matrix: thresholds 0..63 spread so that any 2^k x 2^k block samples them evenly.
constexpr unsigned char bayer[8][8] = {
    {0, 32, 8, 40, 2, 34, 10, 42},  {48, 16, 56, 24, 50, 18, 58, 26}, {12, 44, 4, 36, 14, 46, 6, 38},
    {60, 28, 52, 20, 62, 30, 54, 22}, {3, 35, 11, 43, 1, 33, 9, 41},   {51, 19, 59, 27, 49, 17, 57, 25},
    {15, 47, 7, 39, 13, 45, 5, 37},  {63, 31, 55, 23, 61, 29, 53, 21},
};

// One channel value v (0..255) on `levels` levels, rounded up where its fraction between two
// levels exceeds the threshold t (0..63): the mean over the matrix is v.
int dithered_level(int v, int levels, int t)
{
    int scaled = v * (levels - 1) * 64 / 255;  // in 64ths of a level step
    int level = scaled / 64, fraction = scaled % 64;
    return std::min(levels - 1, level + (fraction > t ? 1 : 0));
}

std::string gif_error(const std::string& path, int code)
{
    const char* text = GifErrorString(code);
    return path + ": cannot write the GIF (" + (text ? text : "unknown giflib error") + ")";
}

}  // namespace

std::vector<std::uint32_t> gif_palette()
{
    std::vector<std::uint32_t> out;
    for (int r = 0; r < red_levels; ++r)
        for (int g = 0; g < green_levels; ++g)
            for (int b = 0; b < blue_levels; ++b) {
                auto rgb = static_cast<std::uint32_t>(level_value(r, red_levels) << 16 |
                                                      level_value(g, green_levels) << 8 | level_value(b, blue_levels));
                out.push_back(rgb);
            }
    for (int k = 1; k <= 256 - cube; ++k) {
        auto v = static_cast<std::uint32_t>(k * 255 / (256 - cube + 1));
        out.push_back(v << 16 | v << 8 | v);
    }
    return out;
}

void dither_to_palette(const render::image_view& frame, std::vector<unsigned char>& out)
{
    out.resize(static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height));
    unsigned char* to = out.data();
    for (int y = 0; y < frame.height; ++y) {
        const std::uint32_t* row = frame.row(y);
        for (int x = 0; x < frame.width; ++x) {
            int t = bayer[y & 7][x & 7];
            std::uint32_t p = row[x];
            int r = dithered_level(static_cast<int>(p >> 16 & 0xff), red_levels, t);
            int g = dithered_level(static_cast<int>(p >> 8 & 0xff), green_levels, t);
            int b = dithered_level(static_cast<int>(p & 0xff), blue_levels, t);
            *to++ = static_cast<unsigned char>((r * green_levels + g) * blue_levels + b);
        }
    }
}

int gif_clock::next_delay()
{
    // Hundredths elapsed after frame n: round(100 n every / rate).
    auto at = [this](long long n) { return (200 * n * every_ + rate_) / (2 * rate_); };
    ++frames_;
    return static_cast<int>(at(frames_) - at(frames_ - 1));
}

struct gif_writer::state {
    GifFileType* file = nullptr;
    std::string part;
    std::vector<unsigned char> indices;
};

gif_writer::gif_writer() = default;

gif_writer::~gif_writer()
{
    if (!s_ || !s_->file) return;
    int code = 0;
    EGifCloseFile(s_->file, &code);
    std::remove(s_->part.c_str());
}

bool gif_writer::open(const std::string& path, int width, int height, std::string& error)
{
    s_ = std::make_unique<state>();
    path_ = path, width_ = width, height_ = height;
    s_->part = path + ".part";
    int code = 0;
    // Created 0666 less the umask, as other files the program writes (giflib's own open uses 0600).
    int fd = ::open(s_->part.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
    if (fd < 0) return error = path + ": cannot create (" + std::strerror(errno) + ")", false;
    s_->file = EGifOpenFileHandle(fd, &code);
    if (!s_->file) {
        ::close(fd);
        std::remove(s_->part.c_str());
        return error = gif_error(path, code), false;
    }
    EGifSetGifVersion(s_->file, true);
    std::vector<std::uint32_t> colours = gif_palette();
    std::vector<GifColorType> entries;
    for (std::uint32_t c : colours)
        entries.push_back({static_cast<GifByteType>(c >> 16), static_cast<GifByteType>(c >> 8), static_cast<GifByteType>(c)});
    ColorMapObject* map = GifMakeMapObject(static_cast<int>(entries.size()), entries.data());
    int put = EGifPutScreenDesc(s_->file, width, height, 8, 0, map);
    GifFreeMapObject(map);
    if (put == GIF_ERROR) return error = gif_error(path, s_->file->Error), false;
    // Loop forever: the NETSCAPE2.0 application block with a repeat count of 0.
    const GifByteType app[] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'};
    const GifByteType loop[] = {1, 0, 0};
    if (EGifPutExtensionLeader(s_->file, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
        EGifPutExtensionBlock(s_->file, sizeof app, app) == GIF_ERROR ||
        EGifPutExtensionBlock(s_->file, sizeof loop, loop) == GIF_ERROR || EGifPutExtensionTrailer(s_->file) == GIF_ERROR)
        return error = gif_error(path, s_->file->Error), false;
    return true;
}

bool gif_writer::add(const render::image_view& frame, int delay_hundredths, std::string& error)
{
    if (!s_ || !s_->file) return error = path_ + ": the GIF is not open", false;
    if (frame.width != width_ || frame.height != height_)
        return error = path_ + ": a frame of " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                       " in a GIF of " + std::to_string(width_) + "x" + std::to_string(height_), false;
    GraphicsControlBlock control{};
    control.DisposalMode = DISPOSE_DO_NOT;
    control.DelayTime = std::clamp(delay_hundredths, 0, 65535);
    control.TransparentColor = NO_TRANSPARENT_COLOR;
    GifByteType block[4];
    std::size_t length = EGifGCBToExtension(&control, block);
    if (EGifPutExtension(s_->file, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(length), block) == GIF_ERROR ||
        EGifPutImageDesc(s_->file, 0, 0, width_, height_, false, nullptr) == GIF_ERROR)
        return error = gif_error(path_, s_->file->Error), false;
    dither_to_palette(frame, s_->indices);
    for (int y = 0; y < height_; ++y)
        if (EGifPutLine(s_->file, s_->indices.data() + static_cast<std::size_t>(y) * width_, width_) == GIF_ERROR)
            return error = gif_error(path_, s_->file->Error), false;
    ++frames_;
    return true;
}

bool gif_writer::finish(std::string& error)
{
    if (!s_ || !s_->file) return error = path_ + ": the GIF is not open", false;
    int code = 0;
    int closed = EGifCloseFile(s_->file, &code);
    s_->file = nullptr;
    if (closed == GIF_ERROR) {
        std::remove(s_->part.c_str());
        return error = gif_error(path_, code), false;
    }
    if (std::rename(s_->part.c_str(), path_.c_str()) != 0) {
        error = path_ + ": cannot replace (" + std::strerror(errno) + ")";
        std::remove(s_->part.c_str());
        return false;
    }
    return true;
}

}  // namespace platform
