#pragma once
// What the domains' random draws share: a range of integers given as "N" or "LO-HI".
#include <charconv>
#include <optional>
#include <string_view>

namespace hybrid_gen {

struct range {
    int lo = 0, hi = 0;
    bool operator==(const range&) const = default;
};

/// "N" or "LO-HI" (0 <= LO <= HI), or nullopt.
inline std::optional<range> parse_range(std::string_view text) {
    auto number = [](std::string_view s) -> std::optional<int> {
        int x = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
        if (s.empty() || ec != std::errc{} || end != s.data() + s.size() || x < 0) return std::nullopt;
        return x;
    };
    const auto dash = text.find('-');
    const auto lo = number(text.substr(0, dash));
    const auto hi = dash == std::string_view::npos ? lo : number(text.substr(dash + 1));
    if (!lo || !hi || *hi < *lo) return std::nullopt;
    return range{*lo, *hi};
}

} // namespace hybrid_gen
