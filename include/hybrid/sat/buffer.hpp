#pragma once
// hybrid::sat::buffer — the growable array of the trail and the conflict analysis: an
// append is a compare and a store, and growing is a separate call that is never inlined.
//
// std::vector's push_back is the same operation, but whether the compiler inlines it
// into assign, analyze and lit_redundant depends on how large their callers have grown: in the
// same search with a different propagator, the out-of-line calls took 16 % of the run
// time (ll-04 PRE ALL) against 6 %. This append is small and forced inline.
#include <algorithm>
#include <cassert>
#include <cstddef>
#include <span>
#include <type_traits>
#include <vector>

namespace hybrid::sat {

template <class T> class buffer {
    static_assert(std::is_trivially_copyable_v<T>, "hybrid::sat::buffer holds plain values");

public:
    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    void clear() { size_ = 0; }

    // Forced: GCC left even this body out of line in lit_redundant (10 % of rm-01's
    // ALL without checks), the same whim as with std::vector.
    [[gnu::always_inline]] void push_back(T x) {
        if (size_ == storage_.size()) grow();
        storage_[size_++] = x;
    }
    void pop_back() {
        assert(size_ > 0);
        --size_;
    }
    /// Requires: n <= size() (only shrinks: the elements kept are unchanged).
    void shrink(std::size_t n) {
        assert(n <= size_);
        size_ = n;
    }
    template <class It> void assign(It first, It last) {
        clear();
        for (; first != last; ++first) push_back(*first);
    }

    T& operator[](std::size_t i) {
        assert(i < size_);
        return storage_[i];
    }
    const T& operator[](std::size_t i) const {
        assert(i < size_);
        return storage_[i];
    }
    T& back() { return (*this)[size_ - 1]; }
    const T& back() const { return (*this)[size_ - 1]; }
    T* begin() { return storage_.data(); }
    T* end() { return storage_.data() + size_; }
    const T* begin() const { return storage_.data(); }
    const T* end() const { return storage_.data() + size_; }
    operator std::span<const T>() const { return {storage_.data(), size_}; }

private:
    [[gnu::noinline]] void grow() { storage_.resize(std::max<std::size_t>(16, 2 * storage_.size())); }

    std::vector<T> storage_; // storage_.size() is the capacity; [size_, capacity) is unused
    std::size_t size_ = 0;
};

} // namespace hybrid::sat
