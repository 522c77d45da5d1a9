// The null sink: frames go nowhere (benchmarks, runs that only hash frames).
#pragma once

#include <memory>

#include "host/video.h"

namespace platform {

std::unique_ptr<host::frame_sink> open_null(int width, int height);

}  // namespace platform
