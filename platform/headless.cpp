// Dump sinks: PNG (via png.h) or raw frames, every Nth, into a folder.
//
// Drives: files. Depends on: render::convert (rotation), png.h (libpng),
// rawdump.h (raw frames and their .geometry sidecars). Restores: nothing. A
// raw frame is exactly the bytes a screen of that format would hold: rows of
// width * bytes_per_pixel bytes, no header; the sidecar and banner.txt give
// the size and format; tools/fbdump2png turns one into a PNG, and so does
// `ffmpeg -f rawvideo -pixel_format bgr0 -video_size 640x480 -i frame-000000.raw`.
#include "headless.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include "host/system.h"
#include "png.h"
#include "rawdump.h"

namespace platform {
namespace {

bool make_dirs(const std::string& path, std::string& error)
{
    for (std::size_t at = 1; at <= path.size(); ++at) {
        if (at != path.size() && path[at] != '/')
            continue;
        std::string part = path.substr(0, at);
        if (mkdir(part.c_str(), 0777) != 0 && errno != EEXIST) {
            error = "dump: cannot create folder " + part + ": " + std::strerror(errno);
            return false;
        }
    }
    struct stat st {};
    if (stat(path.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
        error = "dump: " + path + " is not a folder";
        return false;
    }
    return true;
}

bool write_file(const std::string& path, const void* data, std::size_t size, std::string& error)
{
    FILE* f = std::fopen(path.c_str(), "wb");
    bool ok = f != nullptr && std::fwrite(data, 1, size, f) == size;
    if (f != nullptr && std::fclose(f) != 0)
        ok = false;
    if (!ok)
        error = "dump: cannot write " + path + ": " + std::strerror(errno);
    return ok;
}

std::string frame_path(const std::string& dir, long long n, const char* ext)
{
    char name[40];
    std::snprintf(name, sizeof name, "/frame-%06lld.%s", n, ext);
    return dir + name;
}

class dump_sink final : public host::frame_sink {
public:
    explicit dump_sink(const dump_options& o) : o_(o)
    {
        bool portrait = o.rotate == render::rotation::r90 || o.rotate == render::rotation::r270;
        out_w_ = portrait ? o.height : o.width;
        out_h_ = portrait ? o.width : o.height;
    }

    host::video_mode mode() override { return {o_.width, o_.height}; }

    std::string banner() const override
    {
        std::string kind = o_.png ? "png" : std::string("raw ") + render::format_name(o_.raw_format);
        return kind + " " + o_.dir + "/: " + std::to_string(out_w_) + "x" + std::to_string(out_h_) + ", stride " +
               std::to_string(stride()) + ", every " + std::to_string(o_.every) + " frame(s), rotation " +
               std::to_string(90 * static_cast<int>(o_.rotate));
    }

    void present(const render::image_view& frame) override
    {
        long long n = count_++;
        if (n % o_.every != 0 || frame.width != o_.width || frame.height != o_.height)
            return;
        std::string path = frame_path(o_.dir, n, o_.png ? "png" : "raw"), error;
        // Rotation first (lossless, into the working format), then the
        // writer's own conversion: dithering lands in screen coordinates,
        // exactly as on a rotated framebuffer.
        render::image_view picture = frame;
        if (o_.rotate != render::rotation::r0) {
            if (rotated_.width() != out_w_ || rotated_.height() != out_h_)
                rotated_ = render::canvas(out_w_, out_h_);
            render::convert(frame, render::pixel_format::xrgb8888, rotated_.row(0),
                            static_cast<std::size_t>(rotated_.stride()) * 4, false, o_.rotate);
            picture = rotated_.view();
        }
        bool ok = o_.png ? write_png(path, picture, error)
                         : write_raw_dump(path, picture, o_.raw_format, o_.dither, error);
        if (!ok)
            host::fatal(error.c_str());
    }

private:
    std::size_t stride() const
    {
        int bpp = o_.png ? 4 : render::bytes_per_pixel(o_.raw_format);
        return static_cast<std::size_t>(out_w_) * static_cast<std::size_t>(bpp);
    }

    dump_options o_;
    int out_w_ = 0, out_h_ = 0;
    long long count_ = 0;
    render::canvas rotated_;
};

}  // namespace

bool start_readback(const std::string& dir, const std::string& banner, std::string& error)
{
    std::string line = banner + "\n";
    return make_dirs(dir, error) && write_file(dir + "/banner.txt", line.data(), line.size(), error);
}

bool write_readback(const std::string& dir, long long frame, const unsigned char* first, std::size_t stride, int width,
                    int height, render::pixel_format format, std::string& error)
{
    std::size_t row_bytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(render::bytes_per_pixel(format));
    std::vector<unsigned char> bytes(row_bytes * static_cast<std::size_t>(height));
    for (int y = 0; y < height; ++y)
        std::memcpy(bytes.data() + static_cast<std::size_t>(y) * row_bytes, first + static_cast<std::size_t>(y) * stride,
                    row_bytes);
    std::string path = frame_path(dir, frame, "raw");
    char sidecar[160];
    int n = std::snprintf(sidecar, sizeof sidecar, "fbdump width=%d height=%d stride=%zu format=%s\n", width, height,
                          row_bytes, render::format_name(format));
    return write_file(path, bytes.data(), bytes.size(), error) &&
           write_file(path + ".geometry", sidecar, static_cast<std::size_t>(n), error);
}

std::unique_ptr<host::frame_sink> open_dump(const dump_options& o, std::string& error)
{
    if (!make_dirs(o.dir, error))
        return nullptr;
    auto sink = std::make_unique<dump_sink>(o);
    std::string banner = sink->banner() + "\n";
    if (!write_file(o.dir + "/banner.txt", banner.data(), banner.size(), error))
        return nullptr;
    return sink;
}

}  // namespace platform
