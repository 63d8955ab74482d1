#pragma once
// A set of packed states with dense indices: the states in one flat array,
// an open-addressing index over them (linear probing, power-of-two size,
// grown at load 1/2). A slot holds the index and 32 bits of the state's hash,
// so that a probe reads a state only when the hashes agree. Indices are
// stable; nothing is ever removed.
#include <cstdint>
#include <vector>

#include "packed_state.hpp"

namespace hybrid::search::states {

class state_table {
public:
    static constexpr std::uint32_t none = UINT32_MAX;

    explicit state_table(int words) : words_(words) { slots_.assign(16, empty); }

    std::uint32_t size() const { return static_cast<std::uint32_t>(data_.size() / words_); }
    const word* at(std::uint32_t i) const { return data_.data() + static_cast<std::size_t>(i) * words_; }
    std::size_t bytes() const { return data_.capacity() * sizeof(word) + slots_.capacity() * sizeof(std::uint64_t); }

    /// The index of s, inserting it when new; `inserted` says which.
    std::uint32_t insert(const word* s, bool& inserted) {
        if (2 * (size() + 1) > slots_.size()) grow();
        const std::size_t full = hash(s), mask = slots_.size() - 1;
        const std::uint64_t tag = tag_of(full);
        std::size_t h = full & mask;
        while (slots_[h] != empty) {
            if ((slots_[h] & tag_mask) == tag && equal(at(index_of(slots_[h])), s)) {
                inserted = false;
                return index_of(slots_[h]);
            }
            h = (h + 1) & mask;
        }
        std::uint32_t i = size();
        data_.insert(data_.end(), s, s + words_);
        slots_[h] = tag | i;
        inserted = true;
        return i;
    }

    std::uint32_t find(const word* s) const {
        const std::size_t full = hash(s), mask = slots_.size() - 1;
        const std::uint64_t tag = tag_of(full);
        std::size_t h = full & mask;
        while (slots_[h] != empty) {
            if ((slots_[h] & tag_mask) == tag && equal(at(index_of(slots_[h])), s)) return index_of(slots_[h]);
            h = (h + 1) & mask;
        }
        return none;
    }

    /// Empties the set and gives its memory back.
    void clear() {
        data_ = std::vector<word>(); // not "= {}": that keeps the capacity
        slots_ = std::vector<std::uint64_t>(16, empty);
    }

private:
    bool equal(const word* a, const word* b) const {
        for (int w = 0; w < words_; ++w)
            if (a[w] != b[w]) return false;
        return true;
    }
    std::size_t hash(const word* s) const {
        word h = 0x9e3779b97f4a7c15ull;
        for (int w = 0; w < words_; ++w) {
            h ^= s[w] + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
            h *= 0xff51afd7ed558ccdull;
            h ^= h >> 33;
        }
        // The index keeps the low bits: mix every bit of the state into them.
        h *= 0xc4ceb9fe1a85ec53ull;
        h ^= h >> 29;
        return static_cast<std::size_t>(h);
    }
    static constexpr std::uint64_t empty = ~std::uint64_t{0}; // index none: never a state's
    static constexpr std::uint64_t tag_mask = ~std::uint64_t{0} << 32;
    static std::uint64_t tag_of(std::size_t hash) { return static_cast<std::uint64_t>(hash) & tag_mask; }
    static std::uint32_t index_of(std::uint64_t slot) { return static_cast<std::uint32_t>(slot); }
    void grow() {
        std::vector<std::uint64_t> old(slots_.size() * 2, empty);
        old.swap(slots_);
        std::size_t mask = slots_.size() - 1;
        for (auto e : old) {
            if (e == empty) continue;
            std::size_t h = hash(at(index_of(e))) & mask;
            while (slots_[h] != empty) h = (h + 1) & mask;
            slots_[h] = e;
        }
    }

    int words_;
    std::vector<word> data_;
    std::vector<std::uint64_t> slots_;
};

} // namespace hybrid::search::states
