// xoshiro256** and the distributions over it (see random.h).
#include "shell/random.h"

#include <cmath>

#include "shell/portable_math.h"
#include "shell/state_hash.h"

namespace shell {
namespace {

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

// splitmix64: turns any seed (even 0) into well-mixed, non-zero state words.
std::uint64_t splitmix(std::uint64_t& x)
{
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

constexpr double poisson_chunk = 16.0;
constexpr double poisson_max_mean = 1e7;

}  // namespace

rng::rng(std::uint64_t seed, std::uint64_t stream)
{
    std::uint64_t x = seed ^ (stream * 0xd1b54a32d192ed03ull);
    for (auto& word : s_) word = splitmix(x);
}

std::uint64_t rng::next_u64()
{
    std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
}

// Rejects the draws below 2^64 mod n, so each residue has the same number
// of preimages.
std::uint64_t rng::below(std::uint64_t n)
{
    if (n == 0) return 0;
    std::uint64_t threshold = (0 - n) % n;
    for (;;) {
        std::uint64_t r = next_u64();
        if (r >= threshold) return r % n;
    }
}

std::int64_t rng::between(std::int64_t lo, std::int64_t hi)
{
    if (hi <= lo) return lo;
    std::uint64_t span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo) + 1;
    std::uint64_t offset = span == 0 ? next_u64() : below(span);
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(lo) + offset);
}

double rng::uniform01() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

double rng::uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

bool rng::chance(double p) { return uniform01() < p; }

// Knuth's product method: count uniforms until their product drops below
// e^-mean. Exact in distribution; used only for means up to poisson_chunk.
std::int64_t rng::small_poisson(double mean)
{
    double limit = portable_exp(-mean);
    std::int64_t count = 0;
    double product = uniform01();
    while (product >= limit) {
        ++count;
        product *= uniform01();
    }
    return count;
}

// A sum of independent Poisson variables is Poisson with the summed mean,
// so large means are split into chunks the product method handles.
std::int64_t rng::poisson(double mean)
{
    if (!(mean > 0)) return 0;
    if (mean > poisson_max_mean) mean = poisson_max_mean;
    std::int64_t total = 0;
    while (mean > poisson_chunk) {
        total += small_poisson(poisson_chunk);
        mean -= poisson_chunk;
    }
    return total + small_poisson(mean);
}

double rng::normal(double mean, double sd)
{
    for (;;) {
        double u = 2 * uniform01() - 1;
        double v = 2 * uniform01() - 1;
        double s = u * u + v * v;
        if (s >= 1 || s == 0) continue;
        return mean + sd * u * std::sqrt(-2 * portable_log(s) / s);
    }
}

void rng::hash_into(state_hash& h) const
{
    for (auto word : s_) h.add(word);
}

}  // namespace shell
