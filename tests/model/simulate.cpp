// model/simulate.hpp: the step rules, effects, conditional effects and inertia
// of the directly executed transition system.
#include <catch2/catch.hpp>

#include "support/plan_text.hpp"
#include "support/toy_domain.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace simulate_test {
using hybrid::model::simulator;
using hybrid::model::state;

namespace {
struct fixture {
    toy::instance in{.cells = 3};
    hybrid::model::ground_problem g = hybrid::model::lower<toy::domain>(in);
    simulator sim{g};
    std::vector<std::int32_t> step(const std::string& text) const { return test_support::plan_of(g, text).steps.at(0); }
    // on(0), on(1), on(2), at()=0, at()=1, at()=2
    static state make(std::vector<int> lamps, int at) {
        state s(6, false);
        for (int l : lamps) s[l] = true;
        s[3 + at] = true;
        return s;
    }
};
} // namespace

TEST_CASE("simulate: step rules") {
    fixture f;
    auto s0 = f.g.initial;
    CHECK(f.sim.refuse_step(s0, {}) == "the step has no action, and the step rules ask for at least one");
    CHECK(f.sim.refuse_step(s0, f.step("jump(2)")) == "jump(2) is never applicable");
    CHECK(f.sim.refuse_step(s0, f.step("move(R) move(L)")).has_value()); // move(L) off the line, and two moves
    auto at1 = fixture::make({}, 1);
    CHECK(f.sim.refuse_step(at1, f.step("move(R) move(L)")) == "two actions of one at-most-one group");
    CHECK(f.sim.refuse_step(at1, f.step("move(R) jump(0)")) == "actions of two exclusive groups share the step");
    CHECK(f.sim.refuse_step(at1, f.step("jump(0) jump(1)")) == "two actions of one at-most-one group");
    auto why = f.sim.refuse_step(s0, f.step("toggle(1)"));
    REQUIRE(why);
    CHECK_THAT(*why, Catch::Contains("precondition") && Catch::Contains("!toggle(1)") && Catch::Contains("at()=1"));
    CHECK(f.sim.refuse_step(s0, f.step("move(L)")).has_value()); // never off the line
    CHECK_FALSE(f.sim.refuse_step(s0, f.step("toggle(0) move(R)")));
    CHECK_FALSE(f.sim.refuse_step(s0, f.step("toggle(0) jump(1)")));
}

TEST_CASE("simulate: effects, conditional effects and inertia") {
    fixture f;
    auto s0 = f.g.initial;
    // toggle(0) turns lamp 0 on; the position stays (inertia).
    auto s1 = f.sim.successor(s0, f.step("toggle(0)"));
    REQUIRE(s1);
    CHECK(*s1 == fixture::make({0}, 0));
    // toggling again turns it off (the other conditional effect).
    auto s2 = f.sim.successor(*s1, f.step("toggle(0)"));
    REQUIRE(s2);
    CHECK(*s2 == fixture::make({}, 0));
    // a move changes the functional fluent's value (old value off) and nothing else.
    auto s3 = f.sim.successor(fixture::make({0, 2}, 0), f.step("move(R)"));
    REQUIRE(s3);
    CHECK(*s3 == fixture::make({0, 2}, 1));
    // effects read S_t: toggling while moving away toggles the lamp left behind.
    auto s4 = f.sim.successor(fixture::make({1}, 1), f.step("toggle(1) move(R)"));
    REQUIRE(s4);
    CHECK(*s4 == fixture::make({}, 2));
    // jumping to the current cell changes nothing.
    auto s5 = f.sim.successor(fixture::make({2}, 1), f.step("jump(1)"));
    REQUIRE(s5);
    CHECK(*s5 == fixture::make({2}, 1));
}

TEST_CASE("simulate: two effects giving a functional fluent two values disagree") {
    fixture f;
    // The step rules forbid this pair; successor alone sees two new positions.
    CHECK_FALSE(f.sim.successor(f.g.initial, f.step("move(R) jump(0)")));
}

TEST_CASE("simulate: state invariants and the goal") {
    fixture f;
    state broken(6, false);
    CHECK(f.sim.refuse_state(broken) == "a functional fluent has 0 values");
    broken[3] = broken[4] = true;
    CHECK(f.sim.refuse_state(broken) == "a functional fluent has 2 values");
    CHECK_FALSE(f.sim.refuse_state(f.g.initial));
    CHECK_FALSE(f.sim.goal_holds(fixture::make({0, 1}, 2)));
    CHECK(f.sim.goal_holds(fixture::make({0, 1, 2}, 2)));
}

TEST_CASE("simulate: a whole plan's history") {
    fixture f;
    std::vector<state> h;
    auto p = test_support::plan_of(f.g, "toggle(0) move(R);toggle(1) move(R);toggle(2)");
    CHECK_FALSE(f.sim.run(p, h));
    REQUIRE(h.size() == 4);
    CHECK(h[1] == fixture::make({0}, 1));
    CHECK(h[2] == fixture::make({0, 1}, 2));
    CHECK(h[3] == fixture::make({0, 1, 2}, 2));
    CHECK(f.sim.run(test_support::plan_of(f.g, "toggle(0);toggle(1)"), h) ==
          std::optional<std::string>(std::string("step 1: a precondition or step rule fails: !toggle(1) | at()=1")));
    CHECK(f.sim.run(test_support::plan_of(f.g, "toggle(0)"), h) == "the goal does not hold in the final state");
}

} // namespace simulate_test
