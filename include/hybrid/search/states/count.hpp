#pragma once
// Path counts: unsigned 128-bit integers that saturate instead of wrapping,
// so a count is exact or says that it is not (saturated() = at least 2^128 - 1).
#include <cstdint>
#include <string>

namespace hybrid::search::states {

__extension__ typedef unsigned __int128 path_count;

inline constexpr path_count saturated_count = ~path_count{0};

inline path_count add_saturating(path_count a, path_count b) {
    path_count s = a + b;
    return s < a ? saturated_count : s;
}

/// Decimal text of a count; a saturated one is written ">=" and the maximum.
inline std::string to_string(path_count c) {
    const bool sat = c == saturated_count;
    std::string s;
    do {
        s.insert(s.begin(), static_cast<char>('0' + static_cast<int>(c % 10)));
        c /= 10;
    } while (c);
    return sat ? ">=" + s : s;
}

/// The count as a 64-bit integer, clamped.
inline std::uint64_t clamp64(path_count c) { return c > UINT64_MAX ? UINT64_MAX : static_cast<std::uint64_t>(c); }

} // namespace hybrid::search::states
