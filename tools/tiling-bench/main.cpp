// make bench, tiling part: generating balls, walking and reversing, flying with re-anchoring.
// Each figure is a median of repeated runs in process CPU time; the ratio compares the ball
// with a plain memcpy of as many bytes as its tiles take, measured here on the same machine.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <functional>
#include <random>
#include <vector>

#include "tiling/anchor.h"
#include "tiling/explore.h"
#include "tiling/frames.h"

namespace {

double cpu_ms() { return 1000.0 * static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

double median_ms(int runs, const std::function<void()>& work)
{
    std::vector<double> t;
    for (int i = 0; i < runs; ++i) {
        double start = cpu_ms();
        work();
        t.push_back(cpu_ms() - start);
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

void bench_ball()
{
    std::size_t tiles_made = 0;
    double ball = median_ms(9, [&] {
        tiling::tessellation tiles;
        tiling::ring_sizes(tiles, 10);
        tiles_made = tiles.size();
    });
    std::size_t bytes = tiles_made * tiling::tessellation::bytes_per_tile();
    std::vector<char> from(bytes, 1), to(bytes);
    double copy = median_ms(9, [&] {
        for (int r = 0; r < 10; ++r) {
            from[r] = static_cast<char>(r);
            std::memcpy(to.data(), from.data(), bytes);
        }
    }) / 10;
    std::printf("tiling: ball of radius 10: %zu tiles, %zu bytes each, %.2f ms (%.0f x a memcpy of its %.1f MB: %.3f ms)\n",
                tiles_made, tiling::tessellation::bytes_per_tile(), ball, ball / copy, bytes / 1e6, copy);
}

void bench_walk()
{
    std::mt19937_64 rng(1);
    std::uniform_int_distribution<int> turn(1, 6);
    std::vector<int> ks(100000);
    for (int& k : ks) k = turn(rng);
    int end_distance = 0;
    double ms = median_ms(5, [&] {
        tiling::tessellation tiles;
        tiling::walker w;
        for (int k : ks) w = tiling::step(tiles, w, k);
        end_distance = tiles.distance(w.tile);
        w = tiling::step(tiles, w, 0);
        for (std::size_t n = ks.size() - 1; n >= 1; --n) w = tiling::step(tiles, w, tiling::sides - ks[n]);
    });
    std::printf("tiling: random walk of 10^5 steps (to distance %d) and its reversal: %.2f ms\n", end_distance, ms);
}

void bench_flight()
{
    int crossings = 0;
    double ms = median_ms(5, [&] {
        tiling::tessellation tiles;
        tiling::anchored ship;
        math::shift_matrix move = math::canonical(tiling::slide(0.05));
        crossings = 0;
        for (int n = 0; n < 100000; ++n) {
            ship.at = ship.at * move;
            crossings += tiling::reanchor(tiles, ship);
            math::renormalise(ship.at);
        }
    });
    std::printf("tiling: flight of 10^5 ticks (%d tiles crossed) with re-anchoring and renormalising: %.2f ms, %.3f us/tick\n",
                crossings, ms, ms * 10.0 / 1000);
}

}  // namespace

int main()
{
    bench_ball();
    bench_walk();
    bench_flight();
    return 0;
}
