#pragma once
// A state as a few 64-bit words: each state variable (model/state_variables.hpp)
// gets the bits its domain needs, and no variable straddles two words, so
// that reading one is a shift and a mask.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <vector>

#include "../../model/state_variables.hpp"

namespace hybrid::search::states {

using word = std::uint64_t;

class packed_layout {
public:
    explicit packed_layout(const model::state_variables& vars) {
        int bit = 0;
        for (std::int32_t x = 0; x < vars.size(); ++x) {
            const int width = std::max(1, static_cast<int>(std::bit_width(static_cast<unsigned>(vars.domain(x) - 1))));
            if (bit + width > 64) ++words_, bit = 0;
            if (words_ == 0) words_ = 1;
            word_.push_back(words_ - 1);
            shift_.push_back(bit);
            mask_.push_back((word{1} << width) - 1);
            bit += width;
        }
        if (words_ == 0) words_ = 1;
    }

    int words() const { return words_; }

    void pack(const std::int32_t* values, word* out) const {
        for (int w = 0; w < words_; ++w) out[w] = 0;
        for (std::size_t x = 0; x < word_.size(); ++x) out[word_[x]] |= static_cast<word>(values[x]) << shift_[x];
    }
    void unpack(const word* in, std::int32_t* values) const {
        for (std::size_t x = 0; x < word_.size(); ++x)
            values[x] = static_cast<std::int32_t>(in[word_[x]] >> shift_[x] & mask_[x]);
    }

private:
    int words_ = 0;
    std::vector<int> word_, shift_;
    std::vector<word> mask_;
};

} // namespace hybrid::search::states
