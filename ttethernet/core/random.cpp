#include "ttethernet/core/random.h"

namespace tte {
namespace {
std::uint64_t splitmix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}
std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
} // namespace

random_stream::random_stream(std::uint64_t seed, std::string_view component) {
    std::uint64_t h = 0xcbf29ce484222325ULL;   // FNV-1a of the component name
    for (char c : component) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
    std::uint64_t x = seed ^ splitmix64(h);
    for (auto& s : s_) s = splitmix64(x);
}

std::uint64_t random_stream::next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
}

std::int64_t random_stream::uniform(std::int64_t lo, std::int64_t hi) {
    const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;
    if (span == 0) return static_cast<std::int64_t>(next());   // full 64-bit range
    // Lemire's multiply-shift; the bias for spans far below 2^64 is negligible.
    const unsigned __int128 m = static_cast<unsigned __int128>(next()) * span;
    return lo + static_cast<std::int64_t>(m >> 64);
}

double random_stream::unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

} // namespace tte
