// Null sink: accepts frames of a fixed size and drops them.
//
// Drives: nothing. Depends on: nothing. Restores: nothing. It is also the
// smallest example of a sink for a new port.
#include "null.h"

#include <string>

namespace platform {
namespace {

class null_sink final : public host::frame_sink {
public:
    null_sink(int width, int height) : mode_{width, height} {}
    host::video_mode mode() override { return mode_; }
    void present(const render::image_view&) override {}
    std::string banner() const override
    {
        return "null: " + std::to_string(mode_.width) + "x" + std::to_string(mode_.height) + ", frames dropped";
    }

private:
    host::video_mode mode_;
};

}  // namespace

std::unique_ptr<host::frame_sink> open_null(int width, int height)
{
    return std::make_unique<null_sink>(width, height);
}

}  // namespace platform
