#pragma once
// Plain-integer vocabulary of the SAT layer: variables, literals, truth values.
// A variable is an index 0..n-1; a literal is 2·var + sign (MiniSat's encoding),
// so that a literal indexes per-literal arrays (watches) directly.
#include <compare>
#include <cstdint>
#include <cstdlib>

namespace hybrid::sat {

using var = std::int32_t;
inline constexpr var no_var = -1;

struct lit {
    std::uint32_t code = ~0u;

    static constexpr lit positive(var v) { return lit{static_cast<std::uint32_t>(v) << 1}; }
    static constexpr lit negative(var v) { return lit{(static_cast<std::uint32_t>(v) << 1) | 1u}; }
    static constexpr lit make(var v, bool negated) { return negated ? negative(v) : positive(v); }
    /// From a DIMACS integer (non-zero): 3 -> x2, -3 -> ¬x2.
    static constexpr lit from_dimacs(int d) { return d > 0 ? positive(d - 1) : negative(-d - 1); }

    constexpr var variable() const { return static_cast<var>(code >> 1); }
    constexpr bool negated() const { return code & 1u; }
    constexpr int to_dimacs() const { return negated() ? -(variable() + 1) : variable() + 1; }
    constexpr lit operator~() const { return lit{code ^ 1u}; }
    constexpr bool operator==(const lit&) const = default;
    constexpr auto operator<=>(const lit&) const = default;
};
inline constexpr lit no_lit{};

/// Three-valued truth: true, false, unassigned. Stored as a byte in hot arrays.
enum class lbool : std::int8_t { false_ = 0, true_ = 1, undef = 2 };
constexpr lbool to_lbool(bool b) { return b ? lbool::true_ : lbool::false_; }
/// The value of ~l given the value of l.
constexpr lbool flip(lbool v) { return v == lbool::undef ? v : static_cast<lbool>(1 - static_cast<int>(v)); }

/// Result of a solve call; the numeric values are the SAT-competition exit codes.
enum class result : int { unknown = 0, sat = 10, unsat = 20 };

} // namespace hybrid::sat
