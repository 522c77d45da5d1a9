// A run of pixels set to one colour, four at a time (one 16-byte store once
// compiled): the clear, the fused convert-and-clear and the interior of opaque
// shapes all run near memory speed through it.
#pragma once

#include <cstdint>
#include <cstring>

namespace render {

inline void fill_pixels(std::uint32_t* p, int length, std::uint32_t rgb)
{
    const std::uint32_t quad[4] = {rgb, rgb, rgb, rgb};
    int i = 0;
    for (; i + 4 <= length; i += 4)
        std::memcpy(p + i, quad, sizeof quad);
    for (; i < length; ++i)
        p[i] = rgb;
}

}  // namespace render
