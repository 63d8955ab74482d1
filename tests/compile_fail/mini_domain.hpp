#pragma once
// The smallest domain the compile-fail pairs build on: one lamp to switch on,
// two checks.
#include <span>
#include <string_view>

#include <hybrid/plan.hpp>

namespace mini {
struct instance {};
struct lamp : hybrid::fixed_objects<2> {};
struct on : hybrid::boolean_fluent<hybrid::args<lamp>> {
    static constexpr std::string_view name = "on";
};
struct unlisted : hybrid::boolean_fluent<hybrid::args<lamp>> {
    static constexpr std::string_view name = "unlisted";
};
struct first_check {
    static constexpr std::string_view name = "first";
    static void reads(auto& r) { r.template read<on>(0); }
    static bool feasible(const instance&, int, std::span<const int>) { return true; }
};
struct second_check {
    static constexpr std::string_view name = "second";
    static void reads(auto& r) { r.template read<on>(1); }
    static bool feasible(const instance&, int, std::span<const int>) { return true; }
};
struct other_check {
    static constexpr std::string_view name = "other";
    static void reads(auto& r) { r.template read<on>(1); }
    static bool feasible(const instance&, int, std::span<const int>) { return true; }
};
struct switch_on : hybrid::action<hybrid::args<lamp>> {
    static constexpr std::string_view name = "switch_on";
    static void define(auto& a, int l) { a.set(a.template is<on>(l)); }
};
struct domain {
    using instance = mini::instance;
    using fluents = hybrid::list<on, unlisted>;
    using actions = hybrid::list<switch_on>;
    using checks = hybrid::list<first_check, second_check>;
    static void initial(auto&) {}
    static void goal(auto& g) { g.require(g.template is<on>(0)); }
};
} // namespace mini
