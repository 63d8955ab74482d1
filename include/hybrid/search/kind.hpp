#pragma once
// A search template is a tag type with a member alias template engine<D, P...>:
// an engine constructed from (instance, ground problem, solve_options) whose
// run(makespan) returns a solve_result, and a name (what hybrid-plan --search and
// the benchmark's labels call it). The planner takes one as an optional
// argument after the domain (search::sat when none is given).
#include <concepts>

namespace hybrid::search {

template <class S> concept search_template = requires {
    requires S::is_search_template;
    { S::name } -> std::convertible_to<const char*>;
};

} // namespace hybrid::search
