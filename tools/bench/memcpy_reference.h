// The reference the game benchmarks divide their frame times by: one memcpy
// of a whole XRGB8888 frame between two buffers that stay in the cache, the
// median of 21 measurements of at least 2 ms each (so the clock's resolution
// does not count). `now_ms` is the benchmark's own clock, so the frame times
// and the reference are measured alike. The renderer's benchmark prints a
// second, memory-speed reference beside this one.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

namespace bench {

template <class Clock>
double cached_memcpy_ms(std::size_t bytes, Clock now_ms)
{
    std::vector<std::uint8_t> src(bytes, 1), dst(bytes, 2);
    std::vector<double> t;
    for (int run = 0; run < 21; ++run) {
        int reps = 0;
        const double start = now_ms();
        double now = start;
        do {
            std::memcpy(dst.data(), src.data(), bytes);
            src[bytes / 2] ^= dst[bytes / 3];  // keep every copy observable
            ++reps;
            now = now_ms();
        } while (now - start < 2.0);
        t.push_back((now - start) / reps);
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

}  // namespace bench
