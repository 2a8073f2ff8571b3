// Counter-based standard normal deviates: the pair for key (seed, a, b) is a pure function of the three, so a
// model draws only the deviates it uses, in any order, and the rest of the stream does not shift. The counter is
// hashed by the SplitMix64 output function (Steele, Lea, Flood 2014: a bijective 64-bit finaliser), the two
// 53-bit uniforms become two independent N(0, 1) by the Box-Muller transform (Box & Muller 1958).
#pragma once

#include <cmath>
#include <cstdint>

namespace sepnav {

class CounterNormal {
public:
    explicit CounterNormal(std::uint64_t seed) : seed_(finalise(seed ^ 0x5DEECE66DULL)) {}

    struct Pair {
        double z0, z1;
    };
    // Two independent N(0, 1) for key (a, b): e.g. a = epoch index, b = satellite index times the draws per
    // satellite plus the draw.
    Pair pair(std::uint64_t a, std::uint64_t b) const
    {
        const std::uint64_t h = finalise(seed_ + finalise(a * 0x9E3779B97F4A7C15ULL + b));
        const double u1 = static_cast<double>((finalise(h + 1) >> 11) + 1) * 0x1.0p-53;  // (0, 1]
        const double u2 = static_cast<double>(finalise(h + 2) >> 11) * 0x1.0p-53;        // [0, 1)
        const double r = std::sqrt(-2.0 * std::log(u1));
        const double th = 6.283185307179586 * u2;
        return {r * std::cos(th), r * std::sin(th)};
    }

private:
    static std::uint64_t finalise(std::uint64_t z)
    {
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }
    std::uint64_t seed_;
};

}  // namespace sepnav
