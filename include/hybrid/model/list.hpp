#pragma once
// Compile-time lists of types: the domain's fluents, actions and checks, a
// fluent's parameter sets. Deliberately tiny (no metaprogramming library in the
// core headers) so that instantiating a domain stays cheap to compile.
#include <cstddef>
#include <type_traits>

namespace hybrid {

template <class... T> struct list {};

/// Parameters of a fluent or an action: the object sets its arguments range over.
template <class... Sets> using args = list<Sets...>;

namespace detail {

template <class T, class List> struct index_of;
template <class T, class... U> struct index_of<T, list<U...>> {
    static constexpr std::size_t value = [] {
        constexpr bool same[] = {std::is_same_v<T, U>..., false};
        std::size_t i = 0;
        while (i < sizeof...(U) && !same[i]) ++i;
        return i;
    }();
};

template <class List> struct size_of;
template <class... U> struct size_of<list<U...>> { static constexpr std::size_t value = sizeof...(U); };

template <class List, class F> constexpr void for_each_type(F&& f);
template <class... U, class F> constexpr void for_each_type_impl(list<U...>*, F&& f) {
    (f(static_cast<U*>(nullptr)), ...);
}
template <class List, class F> constexpr void for_each_type(F&& f) {
    for_each_type_impl(static_cast<List*>(nullptr), f);
}

template <class List, std::size_t I> struct at;
template <class H, class... U> struct at<list<H, U...>, 0> { using type = H; };
template <class H, class... U, std::size_t I> struct at<list<H, U...>, I> : at<list<U...>, I - 1> {};

} // namespace detail

/// True when List holds T.
template <class T, class List>
inline constexpr bool contains_v = detail::index_of<T, List>::value < detail::size_of<List>::value;
template <class T, class List> inline constexpr std::size_t index_of_v = detail::index_of<T, List>::value;
template <class List> inline constexpr std::size_t size_v = detail::size_of<List>::value;
template <class List, std::size_t I> using at_t = typename detail::at<List, I>::type;
using detail::for_each_type;

} // namespace hybrid
