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

    /// Requires: every key is below `space` (so no key is ~0, the empty slot's mark).
    explicit result_table(std::uint64_t space) : space_(space), dense_(space <= dense_limit) {}

    /// Switches to the flat array, keeping what is recorded: for a caller that is about
    /// to record (nearly) every input, as Pre's precomputation does.
    void make_dense() {
        if (dense_) return;
        dense_ = true;
        flat_.assign(space_, 0);
        for (std::size_t i = 0; i < keys_.size(); ++i)
            if (keys_[i] != empty) flat_[keys_[i]] = results_[i];
        keys_ = {};
        results_ = {};
    }

    /// The result recorded for key: 1 passes, 0 fails, -1 not recorded.
    int find(std::uint64_t key) const {
        assert(key < space_);
        if (dense_) return flat_.empty() ? -1 : static_cast<int>(flat_[key]) - 1;
        if (keys_.empty()) return -1;
        for (std::size_t i = slot(key, keys_.size());; i = (i + 1) & (keys_.size() - 1)) {
            if (keys_[i] == empty) return -1;
            if (keys_[i] == key) return static_cast<int>(results_[i]) - 1;
        }
    }

    /// Records the result for key unless one is recorded; true if it was new.
    bool insert(std::uint64_t key, bool passes) {
        assert(key < space_);
        const std::uint8_t result = passes ? 2 : 1;
        if (dense_) {
            if (flat_.empty()) flat_.assign(space_, 0);
            if (flat_[key] != 0) return false;
            flat_[key] = result;
            ++size_;
            return true;
        }
        if (2 * (size_ + 1) > keys_.size()) grow();
        std::size_t i = slot(key, keys_.size());
        for (; keys_[i] != empty; i = (i + 1) & (keys_.size() - 1))
            if (keys_[i] == key) return false;
        keys_[i] = key;
        results_[i] = result;
        ++size_;
        return true;
    }

    /// The number of keys recorded.
    std::size_t size() const { return size_; }

private:
    static constexpr std::uint64_t empty = ~std::uint64_t{0}; // keys are below space <= ~0
    static std::size_t slot(std::uint64_t key, std::size_t size) {
        key *= 0x9e3779b97f4a7c15ull;
        return static_cast<std::size_t>(key ^ key >> 32) & (size - 1);
    }
    /// Doubles the table (at least 64 slots), keeping the load at most 1/2.
    void grow() {
        std::vector<std::uint64_t> keys(std::max<std::size_t>(64, keys_.size() * 2), empty);
        std::vector<std::uint8_t> results(keys.size(), 0);
        keys.swap(keys_);
        results.swap(results_);
        for (std::size_t j = 0; j < keys.size(); ++j)
            if (keys[j] != empty) {
                std::size_t i = slot(keys[j], keys_.size());
                while (keys_[i] != empty) i = (i + 1) & (keys_.size() - 1);
                keys_[i] = keys[j];
                results_[i] = results[j];
            }
    }

    std::uint64_t space_;
    bool dense_;                        ///< flat_ holds the results, not keys_ and results_
    std::vector<std::uint8_t> flat_;    ///< by key: 0 not recorded, 1 fails, 2 passes
    std::vector<std::uint64_t> keys_;   ///< open addressing: a key, or empty
    std::vector<std::uint8_t> results_; ///< beside keys_: 1 fails, 2 passes
    std::size_t size_ = 0;
};

} // namespace hybrid::strategy
