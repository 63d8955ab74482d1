#pragma once
// The generator's random numbers: SplitMix64 and integer draws by rejection, so that
// a seed gives the same instance with every compiler and standard library (the
// distributions of <random> are implementation-defined).
#include <cstdint>
#include <stdexcept>
#include <utility>

namespace hybrid_gen {

class random {
public:
    explicit random(std::uint64_t seed) : state_(seed) {}

    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }

    /// Uniform in [lo, hi].
    int between(int lo, int hi) {
        if (hi < lo) throw std::logic_error("random::between: empty range");
        const std::uint64_t n = std::uint64_t(hi) - std::uint64_t(lo) + 1;
        const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n); // unbiased: reject the tail
        std::uint64_t x;
        do x = next();
        while (x >= limit);
        return lo + int(x % n);
    }

    /// True with probability `p` (in steps of 2^-32).
    bool chance(double p) { return double(next() >> 32) < p * 4294967296.0; }

    /// Shuffles [first, last) (Fisher–Yates).
    template <class It> void shuffle(It first, It last) {
        for (auto n = last - first; n > 1; --n) std::swap(first[n - 1], first[between(0, int(n) - 1)]);
    }

private:
    std::uint64_t state_;
};

} // namespace hybrid_gen
