#pragma once
// Clauses of three or more literals, stored back to back in one flat array of 32-bit
// words (MiniSat's ClauseAllocator, CaDiCaL's arena): a clause reference is the offset
// of its header, so a watch holds 4 bytes instead of a pointer and the clauses a
// propagation visits lie close together. Deleted clauses are reclaimed by compaction
// (collect_garbage in reduce.hpp), which forwards every live reference.
//
// Binary clauses never live here: they sit in the watch lists (watch.hpp).
//
// Invariants (checked by layout_holds() in debug builds): the words are a sequence of
// whole clauses, each a header and at least three literals; total_words() <= max_words,
// so that every reference is below the binary-reason flag of watch.hpp; wasted_words()
// is the number of words of the clauses marked garbage.
#include <algorithm>
#include <bit>
#include <cassert>
#include <cstdint>
#include <span>
#include <vector>

#include "types.hpp"

namespace hybrid::sat {

using clause_ref = std::uint32_t;

class clause_arena {
public:
    // Header layout: three words, then the literal codes.
    static constexpr std::uint32_t size_word = 0;     // number of literals
    static constexpr std::uint32_t flags_word = 1;    // the flag bits below, and the lbd above them
    static constexpr std::uint32_t activity_word = 2; // a float
    static constexpr std::uint32_t header_words = 3;

    static constexpr std::uint32_t learnt_bit = 1u << 0;
    static constexpr std::uint32_t garbage_bit = 1u << 1;
    static constexpr std::uint32_t used_bit = 1u << 2; // took part in a conflict since the last reduction
    static constexpr unsigned lbd_shift = 3;           // the lbd is the rest of the flags word
    static constexpr std::uint32_t flag_mask = (1u << lbd_shift) - 1;
    static constexpr unsigned max_lbd = ~0u >> lbd_shift;
    static_assert((learnt_bit | garbage_bit | used_bit) == flag_mask, "the flag bits fill the field below the lbd");

    /// The arena never grows beyond this many words: a reason word (watch.hpp) holds either
    /// a clause_ref or a literal under the top bit, so every reference stays below 2^31.
    static constexpr std::size_t max_words = std::size_t{1} << 31;

    /// Room for `words` words (headers and literals) without reallocating.
    void reserve(std::size_t words) { words_.reserve(std::min(words, max_words)); }

    /// Requires: literals.size() >= 3 (binary clauses live in the watch lists); lbd <= max_lbd;
    ///           the clause fits below max_words.
    /// Ensures:  the returned reference is the offset of a header; the literals are stored in
    ///           the given order; the clause is neither garbage nor used, with activity 0.
    clause_ref allocate(std::span<const lit> literals, bool learnt, unsigned lbd) {
        assert(literals.size() >= 3);
        assert(lbd <= max_lbd);
        assert(literals.size() <= max_words - header_words);
        assert(words_.size() <= max_words - header_words - literals.size()); // so the reference is below 2^31
        const auto ref = static_cast<clause_ref>(words_.size());
        words_.push_back(static_cast<std::uint32_t>(literals.size()));
        words_.push_back((learnt ? learnt_bit : 0u) | (lbd << lbd_shift));
        words_.push_back(std::bit_cast<std::uint32_t>(0.0f));
        for (lit l : literals) words_.push_back(l.code);
        return ref;
    }

    std::uint32_t size(clause_ref c) const {
        assert(names_clause(c));
        return words_[c + size_word];
    }
    /// The literal codes of a clause; position 0 is the implied literal when it is a reason.
    std::uint32_t* literals(clause_ref c) {
        assert(names_clause(c));
        return words_.data() + c + header_words;
    }
    const std::uint32_t* literals(clause_ref c) const {
        assert(names_clause(c));
        return words_.data() + c + header_words;
    }
    lit literal(clause_ref c, std::uint32_t i) const {
        assert(i < size(c));
        return lit{words_[c + header_words + i]};
    }

    bool learnt(clause_ref c) const {
        assert(names_clause(c));
        return words_[c + flags_word] & learnt_bit;
    }
    bool garbage(clause_ref c) const {
        assert(names_clause(c));
        return words_[c + flags_word] & garbage_bit;
    }
    bool used(clause_ref c) const {
        assert(names_clause(c));
        return words_[c + flags_word] & used_bit;
    }
    unsigned lbd(clause_ref c) const {
        assert(names_clause(c));
        return words_[c + flags_word] >> lbd_shift;
    }
    void set_used(clause_ref c, bool u) {
        assert(names_clause(c));
        words_[c + flags_word] = (words_[c + flags_word] & ~used_bit) | (u ? used_bit : 0u);
    }
    void set_lbd(clause_ref c, unsigned lbd) {
        assert(names_clause(c) && lbd <= max_lbd);
        words_[c + flags_word] = (words_[c + flags_word] & flag_mask) | (lbd << lbd_shift);
    }
    /// Requires: c is not garbage yet (its words would be counted twice).
    void mark_garbage(clause_ref c) {
        assert(!garbage(c));
        words_[c + flags_word] |= garbage_bit;
        wasted_ += header_words + size(c);
        first_garbage_ = std::min<std::size_t>(first_garbage_, c);
    }
    /// The first clause marked garbage (total_words() when none): compaction moves no
    /// clause before it.
    std::size_t first_garbage() const { return std::min(first_garbage_, words_.size()); }
    float activity(clause_ref c) const {
        assert(names_clause(c));
        return std::bit_cast<float>(words_[c + activity_word]);
    }
    void set_activity(clause_ref c, float a) {
        assert(names_clause(c));
        words_[c + activity_word] = std::bit_cast<std::uint32_t>(a);
    }

    std::size_t total_words() const { return words_.size(); }
    std::size_t wasted_words() const { return wasted_; }
    /// Raw words, for the propagation loop (valid until the next allocation).
    std::uint32_t* data() { return words_.data(); }

    /// Moves the live clauses to the front, in order, and calls forward(old, new) for
    /// each of those after first_garbage(), which all move; after this, every reference
    /// to them not forwarded is invalid, and the references before first_garbage() stay.
    /// Ensures: no clause is garbage; wasted_words() == 0, and the arena shrank by exactly
    ///          the words that were wasted.
    template <class Forward> void compact(Forward&& forward) {
        assert(layout_holds());
#ifndef NDEBUG
        const std::size_t live_words = words_.size() - wasted_;
#endif
        std::size_t to = first_garbage();
        for (std::size_t from = to; from < words_.size();) {
            const std::size_t length = header_words + words_[from + size_word];
            if (!(words_[from + flags_word] & garbage_bit)) {
                if (to != from)
                    for (std::size_t k = 0; k < length; ++k) words_[to + k] = words_[from + k];
                forward(static_cast<clause_ref>(from), static_cast<clause_ref>(to));
                to += length;
            }
            from += length;
        }
        words_.resize(to);
        wasted_ = 0;
        first_garbage_ = no_garbage;
        assert(words_.size() == live_words);
    }

#ifndef NDEBUG
    /// Whether c can be the reference of a clause: its header and literals lie in the arena.
    bool names_clause(clause_ref c) const {
        return words_.size() >= header_words && c <= words_.size() - header_words &&
               words_[c + size_word] <= words_.size() - header_words - c;
    }

    /// The invariants above, by a walk over every clause: O(total_words()).
    bool layout_holds() const {
        assert(words_.size() <= max_words);
        std::size_t wasted = 0;
        std::size_t from = 0;
        while (from < words_.size()) {
            assert(words_.size() - from >= header_words);
            const std::size_t length = header_words + words_[from + size_word];
            assert(words_[from + size_word] >= 3);
            assert(length <= words_.size() - from);
            if (words_[from + flags_word] & garbage_bit) wasted += length;
            from += length;
        }
        assert(from == words_.size());
        assert(wasted == wasted_);
        return true;
    }
#endif

private:
    static constexpr std::size_t no_garbage = ~std::size_t{0};
    std::vector<std::uint32_t> words_;
    std::size_t wasted_ = 0;
    std::size_t first_garbage_ = no_garbage; // the lowest reference marked garbage since the last compaction
};

} // namespace hybrid::sat
