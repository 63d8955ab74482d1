// model/lower.hpp: atoms, actions, static applicability, checks, and the
// misuses caught at run time.
#include <catch2/catch.hpp>

#include <algorithm>

#include "support/toy_domain.hpp"
#include "tutorial/fetch.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace lower_test {
using hybrid::model::lower;

namespace {
std::int32_t index_of(const std::vector<std::string>& names, const std::string& n) {
    auto it = std::find(names.begin(), names.end(), n);
    REQUIRE(it != names.end());
    return static_cast<std::int32_t>(it - names.begin());
}
std::string usage_message(const toy::instance& in) {
    try {
        lower<toy::domain>(in);
    } catch (const hybrid::usage_error& e) {
        return e.what();
    }
    return "";
}
} // namespace

TEST_CASE("lowering the toy domain: atoms, their names and the value groups") {
    toy::instance in;
    auto g = lower<toy::domain>(in);
    CHECK(g.num_atoms == 3 + 3);
    CHECK(g.atom_names == std::vector<std::string>{"on(0)", "on(1)", "on(2)", "at()=0", "at()=1", "at()=2"});
    REQUIRE(g.groups.size() == 1);
    CHECK(g.groups[0].first == 3);
    CHECK(g.groups[0].size == 3);
    CHECK(g.initial == std::vector<bool>{false, false, false, true, false, false});
}

TEST_CASE("lowering the toy domain: actions, labels and static applicability") {
    toy::instance in;
    in.cells = 4;
    auto g = lower<toy::domain>(in);
    CHECK(g.num_actions == 4 + 2 + 4);
    CHECK(g.action_names[index_of(g.action_names, "move(R)")] == "move(R)");
    CHECK(g.action_names.front() == "toggle(0)");
    for (int c = 0; c < 4; ++c)
        CHECK(g.enabled[index_of(g.action_names, "jump(" + std::to_string(c) + ")")] == (c != 3));
    CHECK(std::count(g.enabled.begin(), g.enabled.end(), true) == 9);
    // A disabled action contributes no rule: no step clause or effect mentions it.
    auto disabled = index_of(g.action_names, "jump(3)");
    for (const auto& e : g.effects) CHECK(e.action != disabled);
    for (const auto& c : g.step_clauses)
        for (auto l : c) CHECK(l.index != g.num_atoms + disabled);
    // toggle(c): two conditional effects; jump(c): one unconditional effect.
    auto toggle0 = index_of(g.action_names, "toggle(0)");
    CHECK(std::count_if(g.effects.begin(), g.effects.end(),
                        [&](const auto& e) { return e.action == toggle0 && e.conditions.size() == 1; }) == 2);
    auto jump1 = index_of(g.action_names, "jump(1)");
    CHECK(std::count_if(g.effects.begin(), g.effects.end(),
                        [&](const auto& e) { return e.action == jump1 && e.conditions.empty(); }) == 1);
}

TEST_CASE("lowering the toy domain: step rules become action groups") {
    auto g = lower<toy::domain>(toy::instance{});
    // move (at most one), jump (at most one), all actions (at least one).
    REQUIRE(g.action_groups.size() == 3);
    CHECK(g.exclusive_groups.size() == 1);
    int amo = 0, alo = 0;
    for (const auto& grp : g.action_groups) amo += grp.at_most_one, alo += grp.at_least_one;
    CHECK(amo == 2);
    CHECK(alo == 1);
}

TEST_CASE("lowering the toy domain: ground checks, split per object, with guards") {
    toy::instance in;
    in.cells = 3;
    auto g = lower<toy::domain>(in);
    CHECK(g.check_names == std::vector<std::string>{"power", "glare"});
    REQUIRE(g.checks.size() == 1 + 3);
    CHECK(g.checks[0].kind == 0);
    CHECK(g.checks[0].guards.empty());
    REQUIRE(g.checks[0].inputs.size() == 3);
    for (int i = 0; i < 3; ++i) {
        CHECK(g.checks[0].inputs[i].first == i);
        CHECK(g.checks[0].inputs[i].domain() == 2);
    }
    for (int l = 0; l < 3; ++l) {
        const auto& c = g.checks[1 + l];
        CHECK(c.kind == 1);
        CHECK(c.object == l);
        REQUIRE(c.guards.size() == 1);
        CHECK(c.guards[0] == hybrid::model::literal{l, false});
        REQUIRE(c.inputs.size() == 1);
        CHECK(c.inputs[0].first == 3);
        CHECK(c.inputs[0].domain() == 3);
    }
}

TEST_CASE("lowering refuses an argument outside its object set, naming it") {
    toy::instance in;
    in.toggle_arg_offset = 1; // toggle(2) refers to lamp 3 of 3
    auto msg = usage_message(in);
    CHECK_THAT(msg, Catch::Contains("argument 0 = 3 is outside its object set (size 3)"));
}

TEST_CASE("lowering refuses an initial state with no value or two values for a functional fluent") {
    toy::instance none;
    none.no_initial_position = true;
    CHECK(usage_message(none) == "initial state: at() has no value");
    toy::instance two;
    two.two_positions = true;
    CHECK(usage_message(two) == "initial state: at() has two values");
}

TEST_CASE("lowering the tutorial domain") {
    fetch::instance in;
    in.width = 4, in.height = 3;
    auto g = lower<fetch::domain>(in);
    CHECK(g.num_atoms == 3 * 12 + 1);
    CHECK(g.num_actions == 4 + 4 + 1 + 1);
    CHECK(g.groups.size() == 3);
    CHECK(g.atom_names[0] == "base_at()=0,0");
    CHECK(g.atom_names.back() == "holding()");
    CHECK(std::find(g.action_names.begin(), g.action_names.end(), "drive(N)") != g.action_names.end());
    CHECK(std::find(g.action_names.begin(), g.action_names.end(), "grasp()") != g.action_names.end());
    CHECK(std::all_of(g.enabled.begin(), g.enabled.end(), [](bool b) { return b; }));
    REQUIRE(g.checks.size() == 1);
    CHECK(g.checks[0].inputs.size() == 2);
}

namespace {
struct value_out_of_range : toy::domain {
    static void goal(auto& g) { g.require(g.template is<toy::at>(7)); }
};
struct argument_out_of_range : toy::domain {
    static void goal(auto& g) { g.require(g.template is<toy::on>(5)); }
};
} // namespace

TEST_CASE("range errors name the fluent") {
    toy::instance in;
    CHECK_THROWS_WITH(lower<value_out_of_range>(in), "fluent at: value 7 is outside its value set (size 3)");
    CHECK_THROWS_WITH(lower<argument_out_of_range>(in), "fluent on: argument 0 = 5 is outside its object set (size 3)");
}

} // namespace lower_test
