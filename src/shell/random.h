// The seeded generators: one stream decides gameplay (rocks, waves, turret
// timing), another only cosmetic effects (particles, texture noise), so
// changing a particle setting never changes what happens in the game.
//
// The generator is xoshiro256** (Blackman and Vigna) seeded through
// splitmix64, and every distribution below is written here from integer
// draws and IEEE basic operations: std:: distributions differ between
// standard libraries, and a replay must play the same on every machine.
#pragma once

#include <array>
#include <cstdint>

namespace shell {

class state_hash;

class rng {
public:
    // Streams with different `stream` numbers are independent for one seed.
    explicit rng(std::uint64_t seed = 0, std::uint64_t stream = 0);

    std::uint64_t next_u64();
    std::uint32_t next_u32() { return static_cast<std::uint32_t>(next_u64() >> 32); }

    // Uniform in 0..n-1, without modulo bias; n == 0 gives 0.
    std::uint64_t below(std::uint64_t n);
    // Uniform in lo..hi inclusive (lo <= hi).
    std::int64_t between(std::int64_t lo, std::int64_t hi);
    // Uniform in [0, 1) on the 2^-53 grid.
    double uniform01();
    // Uniform in [lo, hi).
    double uniform(double lo, double hi);
    // True with probability p (clamped to 0..1).
    bool chance(double p);
    // Poisson-distributed count with the given mean (<= 0 gives 0; means
    // above 1e7 are treated as 1e7).
    std::int64_t poisson(double mean);
    // Normal with the given mean and standard deviation (Marsaglia's polar
    // method; the second value of each pair is discarded to keep no state
    // beyond the generator's four words).
    double normal(double mean = 0.0, double sd = 1.0);

    using state_type = std::array<std::uint64_t, 4>;
    const state_type& state() const { return s_; }
    void set_state(const state_type& s) { s_ = s; }
    void hash_into(state_hash& h) const;

private:
    std::int64_t small_poisson(double mean);

    state_type s_;
};

// Stream numbers of the two generators of a game.
inline constexpr std::uint64_t gameplay_stream = 1;
inline constexpr std::uint64_t cosmetic_stream = 2;

struct random_streams {
    explicit random_streams(std::uint64_t seed)
        : gameplay(seed, gameplay_stream), cosmetic(seed, cosmetic_stream)
    {
    }
    rng gameplay;  // part of the simulated state: hashed, replayed
    rng cosmetic;  // never consulted by anything that changes the state
};

}  // namespace shell
