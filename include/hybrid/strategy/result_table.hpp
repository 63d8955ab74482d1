#pragma once
// The results of one check by input key: a flat array over the whole input space when
// it is small, an open-addressing table of the keys seen otherwise. A lookup is an
// array access or a short probe, where std::unordered_map chased a node per key; a
// Pre table of a million inputs fills it a million times.
#include <algorithm>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hybrid::strategy {

class result_table {
public:
    /// Input spaces up to this size get the flat array (one byte per input).
    static constexpr std::uint64_t dense_limit = std::uint64_t{1} << 20;

    /// Requires: every key is below `space`, and space < 2^63 (a key and its result share a word).
    explicit result_table(std::uint64_t space) : space_(space), dense_(space <= dense_limit) {
        assert(space < (std::uint64_t{1} << 63));
    }

    /// Switches to the flat array, keeping what is recorded: for a caller that is about
    /// to record (nearly) every input, as Pre's precomputation does.
    void make_dense() {
        if (dense_) return;
        dense_ = true;
        flat_.assign(space_, 0);
        for (auto e : slots_)
            if (e != empty) flat_[e >> 1] = (e & 1) ? 2 : 1;
        slots_ = {};
    }

    /// The result recorded for key: 1 passes, 0 fails, -1 not recorded.
    int find(std::uint64_t key) const {
        assert(key < space_);
        if (dense_) return flat_.empty() ? -1 : static_cast<int>(flat_[key]) - 1;
        if (slots_.empty()) return -1;
        for (std::size_t i = slot(key, slots_.size());; i = (i + 1) & (slots_.size() - 1)) {
            if (slots_[i] == empty) return -1;
            if ((slots_[i] >> 1) == key) return static_cast<int>(slots_[i] & 1);
        }
    }

    /// Records the result for key unless one is recorded; true if it was new.
    bool insert(std::uint64_t key, bool passes) {
        assert(key < space_);
        if (dense_) {
            if (flat_.empty()) flat_.assign(space_, 0);
            if (flat_[key] != 0) return false;
            flat_[key] = passes ? 2 : 1;
            ++size_;
            return true;
        }
        if (2 * (size_ + 1) > slots_.size()) grow();
        std::size_t i = slot(key, slots_.size());
        for (; slots_[i] != empty; i = (i + 1) & (slots_.size() - 1))
            if ((slots_[i] >> 1) == key) return false;
        slots_[i] = key << 1 | (passes ? 1 : 0);
        ++size_;
        return true;
    }

    /// The number of keys recorded.
    std::size_t size() const { return size_; }

private:
    static constexpr std::uint64_t empty = ~std::uint64_t{0}; // keys are below 2^63
    static std::size_t slot(std::uint64_t key, std::size_t size) {
        key *= 0x9e3779b97f4a7c15ull;
        return static_cast<std::size_t>(key ^ key >> 32) & (size - 1);
    }
    /// Doubles the table (at least 64 slots), keeping the load at most 1/2.
    void grow() {
        std::vector<std::uint64_t> old(std::max<std::size_t>(64, slots_.size() * 2), empty);
        old.swap(slots_);
        for (auto e : old)
            if (e != empty) {
                std::size_t i = slot(e >> 1, slots_.size());
                while (slots_[i] != empty) i = (i + 1) & (slots_.size() - 1);
                slots_[i] = e;
            }
    }

    std::uint64_t space_;
    bool dense_;                       ///< flat_ holds the results, not slots_
    std::vector<std::uint8_t> flat_;   ///< 0 not recorded, 1 fails, 2 passes
    std::vector<std::uint64_t> slots_; ///< key << 1 | result, or empty
    std::size_t size_ = 0;
};

} // namespace hybrid::strategy
