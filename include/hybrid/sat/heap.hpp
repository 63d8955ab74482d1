#pragma once
// A binary max-heap of variables ordered by activity, with a position index so that a
// bumped variable can move up in O(log n) (MiniSat's Heap / VarOrderLt). The activities
// live in the solver and are passed in, so the heap holds no pointer that a move of the
// solver would invalidate.
#include <cassert>
#include <cstdint>
#include <vector>

#include "types.hpp"

namespace hybrid::sat {

class var_heap {
public:
    bool empty() const { return heap_.empty(); }
    std::size_t size() const { return heap_.size(); }
    bool contains(var v) const { return static_cast<std::size_t>(v) < position_.size() && position_[v] >= 0; }
    var top() const {
        assert(ordered_ == heap_.size());
        return heap_.front();
    }

    void reserve(var n) {
        heap_.reserve(static_cast<std::size_t>(n));
        position_.reserve(static_cast<std::size_t>(n));
    }
    void grow(var n) {
        if (static_cast<std::size_t>(n) > position_.size()) position_.resize(n, -1);
    }
    void insert(var v, const std::vector<double>& activity) {
        append(v);
        restore(activity); // sifts those appended before v first, then v
    }
    /// Adds v at the end, out of order (a new variable: an encoding adds thousands before
    /// the first decision). The next operation that needs the order sifts the appended
    /// ones up in turn, as insert would have; remove_if first drops those gone by then.
    void append(var v) {
        grow(v + 1);
        if (position_[v] >= 0) return;
        position_[v] = static_cast<int>(heap_.size());
        heap_.push_back(v);
    }
    /// Restores the order after activity[v] increased.
    void increased(var v, const std::vector<double>& activity) {
        restore(activity);
        sift_up(position_[v], activity);
    }
    var pop(const std::vector<double>& activity) {
        restore(activity);
        const var v = heap_.front();
        heap_.front() = heap_.back();
        position_[heap_.front()] = 0;
        position_[v] = -1;
        heap_.pop_back();
        ordered_ = heap_.size();
        if (heap_.size() > 1) sift_down(0, activity);
        return v;
    }
    /// Drops the variables for which gone(v) holds; the others keep their activities' order.
    template <class Gone> void remove_if(Gone gone, const std::vector<double>& activity) {
        std::size_t kept = 0;
        for (var v : heap_)
            if (gone(v))
                position_[v] = -1;
            else
                heap_[kept++] = v;
        heap_.resize(kept);
        ordered_ = 0;
        restore(activity); // heapify, top-down
    }
    /// The heap property, for tests.
    bool valid(const std::vector<double>& activity) const {
        for (std::size_t i = 1; i < heap_.size(); ++i)
            if (activity[heap_[(i - 1) / 2]] < activity[heap_[i]]) return false;
        return true;
    }

private:
    void restore(const std::vector<double>& activity) {
        for (; ordered_ < heap_.size(); ++ordered_) sift_up(static_cast<int>(ordered_), activity);
    }
    void sift_up(int i, const std::vector<double>& activity) {
        const var v = heap_[i];
        while (i > 0) {
            const int parent = (i - 1) >> 1;
            if (!(activity[v] > activity[heap_[parent]])) break;
            heap_[i] = heap_[parent];
            position_[heap_[i]] = i;
            i = parent;
        }
        heap_[i] = v;
        position_[v] = i;
    }
    void sift_down(int i, const std::vector<double>& activity) {
        const var v = heap_[i];
        const int n = static_cast<int>(heap_.size());
        for (;;) {
            int child = 2 * i + 1;
            if (child >= n) break;
            if (child + 1 < n && activity[heap_[child + 1]] > activity[heap_[child]]) ++child;
            if (!(activity[heap_[child]] > activity[v])) break;
            heap_[i] = heap_[child];
            position_[heap_[i]] = i;
            i = child;
        }
        heap_[i] = v;
        position_[v] = i;
    }

    std::vector<var> heap_;     // heap_[0] has the highest activity
    std::vector<int> position_; // index of a variable in heap_, -1 when absent
    std::size_t ordered_ = 0;   // heap_[0, ordered_) is a heap; the rest was appended since
};

} // namespace hybrid::sat
