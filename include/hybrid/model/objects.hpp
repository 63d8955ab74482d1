#pragma once
// Object sets: the ranges that fluent and action arguments take. A set is sized
// at compile time (fixed_objects<4>: the four legs) or by the instance (a static
// `count(const instance&)`: the grid cells). A set may print its members with a
// static `label(const instance&, int)`; by default a member prints as its index.
#include <concepts>
#include <string>

namespace hybrid {

template <int N> struct fixed_objects {
    static_assert(N > 0, "hybrid::fixed_objects<N>: an object set needs at least one object");
    static constexpr int fixed_size = N;
};

template <class Set, class Instance> concept object_set = requires {
    { Set::fixed_size } -> std::convertible_to<int>;
}
|| requires(const Instance& in) {
    { Set::count(in) } -> std::convertible_to<int>;
};

template <class Set, class Instance> int object_count(const Instance& in) {
    static_assert(object_set<Set, Instance>,
                  "hybrid: an object set must derive from fixed_objects<N> or have static int count(const instance&)");
    if constexpr (requires { Set::fixed_size; })
        return Set::fixed_size;
    else
        return static_cast<int>(Set::count(in));
}

template <class Set, class Instance> std::string object_label(const Instance& in, int i) {
    if constexpr (requires {
                      { Set::label(in, i) } -> std::convertible_to<std::string>;
                  })
        return Set::label(in, i);
    else
        return std::to_string(i);
}

} // namespace hybrid
