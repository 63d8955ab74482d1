#pragma once
// The distinct steps (action sets) a search has used, each stored once, so an
// edge of the layered graph is two integers: its successor and its step. The
// steps lie in one flat array; an open-addressing index (linear probing,
// power-of-two size, grown at load 1/2) finds them by hash, as every edge asks.
#include <cstdint>
#include <span>
#include <vector>

namespace hybrid::search::states {

class step_table {
public:
    step_table() { slots_.assign(16, empty); }

    std::uint32_t intern(const std::vector<std::int32_t>& step) {
        if (2 * (size() + 1) > slots_.size()) grow();
        const std::uint64_t h = hash(step);
        const std::size_t mask = slots_.size() - 1;
        std::size_t i = h & mask;
        const std::uint64_t tag = h & tag_mask;
        while (slots_[i] != empty) {
            if ((slots_[i] & tag_mask) == tag && equal(index_of(slots_[i]), step)) return index_of(slots_[i]);
            i = (i + 1) & mask;
        }
        const auto id = size();
        actions_.insert(actions_.end(), step.begin(), step.end());
        begin_.push_back(static_cast<std::uint32_t>(actions_.size()));
        slots_[i] = tag | id;
        return id;
    }

    /// The actions of step `id`, in increasing order.
    std::span<const std::int32_t> at(std::uint32_t id) const {
        return {actions_.data() + begin_[id], actions_.data() + begin_[id + 1]};
    }

private:
    static constexpr std::uint64_t empty = ~std::uint64_t{0};
    static constexpr std::uint64_t tag_mask = ~std::uint64_t{0} << 32;
    static std::uint32_t index_of(std::uint64_t slot) { return static_cast<std::uint32_t>(slot); }
    std::uint32_t size() const { return static_cast<std::uint32_t>(begin_.size() - 1); }

    template <class Actions> static std::uint64_t hash(const Actions& s) {
        std::uint64_t h = s.size() * 0x9e3779b97f4a7c15ull;
        for (auto a : s) {
            h ^=
                static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
            h *= 0xff51afd7ed558ccdull;
        }
        h ^= h >> 33;
        h *= 0xc4ceb9fe1a85ec53ull;
        h ^= h >> 29;
        return h;
    }
    bool equal(std::uint32_t id, const std::vector<std::int32_t>& step) const {
        const auto s = at(id);
        if (s.size() != step.size()) return false;
        for (std::size_t k = 0; k < s.size(); ++k)
            if (s[k] != step[k]) return false;
        return true;
    }
    void grow() {
        std::vector<std::uint64_t> old(slots_.size() * 2, empty);
        old.swap(slots_);
        const std::size_t mask = slots_.size() - 1;
        for (auto e : old) {
            if (e == empty) continue;
            std::size_t i = hash(at(index_of(e))) & mask;
            while (slots_[i] != empty) i = (i + 1) & mask;
            slots_[i] = e;
        }
    }

    std::vector<std::int32_t> actions_;
    std::vector<std::uint32_t> begin_{0};
    std::vector<std::uint64_t> slots_;
};

} // namespace hybrid::search::states
