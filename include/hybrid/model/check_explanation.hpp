#pragma once
// Why a check failed: for each of its inputs, the values that keep it failing.
// A check may widen the explanation of a failure beyond the failing input
// itself (check.hpp: the optional `explain` hook), so that the one nogood built
// from it rules out every input it covers.
#include <cassert>
#include <cstdint>
#include <span>
#include <vector>

namespace hybrid {

/// A set of inputs of one check, as a product: input i may take any value that
/// allowed(i, v) admits. Built for a failing input v, it starts as v alone (an
/// input that does not matter admits every value); a check's `explain` hook
/// may only add values.
class check_explanation {
public:
    check_explanation() = default;
    /// One input per entry of `domains` (the number of values each input has), nothing allowed.
    explicit check_explanation(std::span<const std::int32_t> domains) {
        offset_.reserve(domains.size() + 1);
        offset_.push_back(0);
        for (auto d : domains) offset_.push_back(offset_.back() + d);
        allowed_.assign(static_cast<std::size_t>(offset_.back()), 0);
    }

    std::size_t inputs() const { return offset_.empty() ? 0 : offset_.size() - 1; }
    int domain(std::size_t i) const { return offset_[i + 1] - offset_[i]; }

    void allow(std::size_t i, int value) {
        assert(0 <= value && value < domain(i));
        allowed_[static_cast<std::size_t>(offset_[i] + value)] = 1;
    }
    /// Input i does not matter to the failure.
    void allow_any(std::size_t i) {
        for (int v = 0; v < domain(i); ++v) allow(i, v);
    }
    bool allowed(std::size_t i, int value) const { return allowed_[static_cast<std::size_t>(offset_[i] + value)]; }
    /// How many values input i may take.
    int count(std::size_t i) const {
        int n = 0;
        for (int v = 0; v < domain(i); ++v) n += allowed(i, v);
        return n;
    }
    bool any(std::size_t i) const { return count(i) == domain(i); }
    /// Whether `values` (one per input) lies in the set.
    bool covers(std::span<const int> values) const {
        for (std::size_t i = 0; i < inputs(); ++i)
            if (!allowed(i, values[i])) return false;
        return true;
    }

private:
    std::vector<std::int32_t> offset_; // input i's values at [offset_[i], offset_[i + 1])
    std::vector<std::uint8_t> allowed_;
};

} // namespace hybrid
