#pragma once
// Clauses of three or more literals, stored back to back in one flat array of 32-bit
// words (MiniSat's ClauseAllocator, CaDiCaL's arena): a clause reference is the offset
// of its header, so a watch holds 4 bytes instead of a pointer and the clauses a
// propagation visits lie close together. Deleted clauses are reclaimed by compaction
// (collect_garbage in reduce.hpp), which forwards every live reference.
//
// Binary clauses never live here: they sit in the watch lists (watch.hpp).
#include <bit>
#include <cstdint>
#include <span>
#include <vector>

#include "types.hpp"

namespace hybrid::sat {

using clause_ref = std::uint32_t;

class clause_arena {
public:
    // Header layout: word 0 = size; word 1 = flags (bit 0 learnt, bit 1 garbage,
    // bit 2 used since the last reduction, bits 3.. lbd); word 2 = activity (a float).
    static constexpr std::uint32_t header_words = 3;

    clause_ref allocate(std::span<const lit> literals, bool learnt, unsigned lbd) {
        const auto ref = static_cast<clause_ref>(words_.size());
        words_.push_back(static_cast<std::uint32_t>(literals.size()));
        words_.push_back((learnt ? 1u : 0u) | (lbd << 3));
        words_.push_back(std::bit_cast<std::uint32_t>(0.0f));
        for (lit l : literals) words_.push_back(l.code);
        return ref;
    }

    std::uint32_t size(clause_ref c) const { return words_[c]; }
    /// The literal codes of a clause; position 0 is the implied literal when it is a reason.
    std::uint32_t* literals(clause_ref c) { return words_.data() + c + header_words; }
    const std::uint32_t* literals(clause_ref c) const { return words_.data() + c + header_words; }
    lit literal(clause_ref c, std::uint32_t i) const { return lit{words_[c + header_words + i]}; }

    bool learnt(clause_ref c) const { return words_[c + 1] & 1u; }
    bool garbage(clause_ref c) const { return words_[c + 1] & 2u; }
    bool used(clause_ref c) const { return words_[c + 1] & 4u; }
    unsigned lbd(clause_ref c) const { return words_[c + 1] >> 3; }
    void set_used(clause_ref c, bool u) { words_[c + 1] = (words_[c + 1] & ~4u) | (u ? 4u : 0u); }
    void set_lbd(clause_ref c, unsigned lbd) { words_[c + 1] = (words_[c + 1] & 7u) | (lbd << 3); }
    void mark_garbage(clause_ref c) {
        words_[c + 1] |= 2u;
        wasted_ += header_words + size(c);
    }
    float activity(clause_ref c) const { return std::bit_cast<float>(words_[c + 2]); }
    void set_activity(clause_ref c, float a) { words_[c + 2] = std::bit_cast<std::uint32_t>(a); }

    std::size_t total_words() const { return words_.size(); }
    std::size_t wasted_words() const { return wasted_; }
    /// Raw words, for the propagation loop (valid until the next allocation).
    std::uint32_t* data() { return words_.data(); }

    /// Moves the live clauses to the front, in order, and calls forward(old, new) for
    /// each of them; after this, every reference not forwarded is invalid.
    template <class Forward>
    void compact(Forward&& forward) {
        std::size_t to = 0;
        for (std::size_t from = 0; from < words_.size();) {
            const std::size_t length = header_words + words_[from];
            if (!(words_[from + 1] & 2u)) {
                if (to != from)
                    for (std::size_t k = 0; k < length; ++k) words_[to + k] = words_[from + k];
                forward(static_cast<clause_ref>(from), static_cast<clause_ref>(to));
                to += length;
            }
            from += length;
        }
        words_.resize(to);
        wasted_ = 0;
    }

private:
    std::vector<std::uint32_t> words_;
    std::size_t wasted_ = 0;
};

} // namespace hybrid::sat
