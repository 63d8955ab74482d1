#pragma once
// A set of packed states with dense indices: the states in one flat array,
// an open-addressing index over them (linear probing, power-of-two size,
// grown at load 1/2). Indices are stable; nothing is ever removed.
#include <cstdint>
#include <vector>

#include "packed_state.hpp"

namespace hybrid::search::states {

class state_table {
public:
    static constexpr std::uint32_t none = UINT32_MAX;

    explicit state_table(int words) : words_(words) { slots_.assign(16, none); }

    std::uint32_t size() const { return static_cast<std::uint32_t>(data_.size() / words_); }
    const word* at(std::uint32_t i) const { return data_.data() + static_cast<std::size_t>(i) * words_; }
    std::size_t bytes() const { return data_.capacity() * sizeof(word) + slots_.capacity() * sizeof(std::uint32_t); }

    /// The index of s, inserting it when new; `inserted` says which.
    std::uint32_t insert(const word* s, bool& inserted) {
        if (2 * (size() + 1) > slots_.size()) grow();
        std::size_t mask = slots_.size() - 1, h = hash(s) & mask;
        while (slots_[h] != none) {
            if (equal(at(slots_[h]), s)) {
                inserted = false;
                return slots_[h];
            }
            h = (h + 1) & mask;
        }
        std::uint32_t i = size();
        data_.insert(data_.end(), s, s + words_);
        slots_[h] = i;
        inserted = true;
        return i;
    }

    std::uint32_t find(const word* s) const {
        std::size_t mask = slots_.size() - 1, h = hash(s) & mask;
        while (slots_[h] != none) {
            if (equal(at(slots_[h]), s)) return slots_[h];
            h = (h + 1) & mask;
        }
        return none;
    }

    void clear() {
        data_ = {};
        slots_.assign(16, none);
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
        return static_cast<std::size_t>(h);
    }
    void grow() {
        std::vector<std::uint32_t> old(slots_.size() * 2, none);
        old.swap(slots_);
        std::size_t mask = slots_.size() - 1;
        for (std::uint32_t i = 0; i < size(); ++i) {
            std::size_t h = hash(at(i)) & mask;
            while (slots_[h] != none) h = (h + 1) & mask;
            slots_[h] = i;
        }
    }

    int words_;
    std::vector<word> data_;
    std::vector<std::uint32_t> slots_;
};

} // namespace hybrid::search::states
