// model/validate.hpp: the independent validator accepts feasible plans and
// rejects wrong ones with a reason.
#include <catch2/catch.hpp>

#include <sstream>

#include <hybrid/model/explain.hpp>

#include "support/plan_text.hpp"
#include "support/toy_domain.hpp"
#include "tutorial/fetch.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace validate_test {
using hybrid::model::validate;

namespace {
std::optional<std::string> check(const toy::instance& in, const std::string& text, bool with_checks = true) {
    auto g = hybrid::model::lower<toy::domain>(in);
    return validate<toy::domain>(in, g, test_support::plan_of(g, text), with_checks);
}
} // namespace

TEST_CASE("validate: a feasible plan passes") {
    toy::instance in{.cells = 2, .max_on = 2};
    CHECK_FALSE(check(in, "toggle(0) move(R);toggle(1)"));
    CHECK_FALSE(check(in, "toggle(0);move(R);toggle(1)"));
}

TEST_CASE("validate: wrong plans are rejected with the reason") {
    toy::instance in{.cells = 2, .max_on = 2};
    CHECK(check(in, "toggle(0)") == "the goal does not hold in the final state");
    CHECK(check(in, "toggle(0);toggle(1)") == "step 1: a precondition or step rule fails: !toggle(1) | at()=1");
    CHECK(check(in, "toggle(0) move(R); ;toggle(1)") ==
          "step 1: the step has no action, and the step rules ask for at least one");
    CHECK(check(in, "toggle(0) jump(1);toggle(1)") == "step 0: jump(1) is never applicable");
}

TEST_CASE("validate: a failing check is named with its state and object") {
    toy::instance tight{.cells = 2, .max_on = 1};
    CHECK(check(tight, "toggle(0) move(R);toggle(1)") == "S2: check power (object 0) fails");
    CHECK_FALSE(check(tight, "toggle(0) move(R);toggle(1)", false)); // a candidate all the same
    toy::instance glare{.cells = 2, .max_on = 2, .forbidden = 1};
    CHECK(check(glare, "toggle(0) move(R);toggle(1)") == "S1: check glare (object 0) fails");
    // the guard: glare of lamp 0 does not apply while lamp 0 is off.
    CHECK_FALSE(check(glare, "move(R);toggle(1) move(L);toggle(0)"));
}

TEST_CASE("validate: the tutorial domain") {
    fetch::instance in;
    in.width = 3, in.height = 1;
    in.base = 0, in.hand = 1, in.cup = 1, in.goal = 2;
    auto g = hybrid::model::lower<fetch::domain>(in);
    auto ok = test_support::plan_of(g, "grasp();drive(E);reach(E);release()");
    CHECK_FALSE(validate<fetch::domain>(in, g, ok));
    // the hand two cells from the base is out of reach:
    auto far = test_support::plan_of(g, "grasp();reach(E);release();drive(E)");
    auto why = validate<fetch::domain>(in, g, far);
    REQUIRE(why);
    CHECK(*why == "S2: check reach (object 0) fails");
    CHECK_FALSE(validate<fetch::domain>(in, g, far, false));
}

TEST_CASE("validate: an action id that does not exist is refused, not read") {
    toy::instance in{.cells = 2, .max_on = 2};
    auto g = hybrid::model::lower<toy::domain>(in);
    const std::string range = " does not exist (the problem has " + std::to_string(g.num_actions) +
                              " actions, ids 0.." + std::to_string(g.num_actions - 1) + ")";
    CHECK(validate<toy::domain>(in, g, hybrid::plan{{{999999}}}) == "step 0: action id 999999" + range);
    CHECK(validate<toy::domain>(in, g, hybrid::plan{{{0}, {-1}}}) == "step 1: action id -1" + range);
    CHECK(validate<toy::domain>(in, g, hybrid::plan{{{0, 0}}}) == "step 0: toggle(0) is listed twice in one step");
    CHECK_THROWS_AS(hybrid::canonical(g, hybrid::plan{{{999999}}}), hybrid::input_error);
    CHECK_THROWS_WITH(hybrid::canonical(g, hybrid::plan{{{}, {-1}}}), "plan step 1: action id -1" + range);
}

TEST_CASE("parse_plan: the inverse of canonical, empty steps included") {
    toy::instance in{.cells = 3, .max_on = 2};
    auto g = hybrid::model::lower<toy::domain>(in);
    for (std::string text : {"move(R) toggle(0);jump(1);toggle(1)", "toggle(0);;toggle(1)", ";;", "toggle(0);",
                             ";move(R)", "jump(0) toggle(0)"}) {
        CAPTURE(text);
        auto p = hybrid::parse_plan(g, text);
        CHECK(hybrid::canonical(g, p) == text);
        CHECK(hybrid::parse_plan(g, hybrid::canonical(g, p)) == p);
    }
    CHECK(hybrid::parse_plan(g, "toggle(0);;toggle(1)").steps.size() == 3);
    CHECK(hybrid::parse_plan(g, "toggle(0);;toggle(1)").steps[1].empty());
    // "" is makespan 0, or one empty step when the makespan says so.
    CHECK(hybrid::parse_plan(g, "").steps.empty());
    CHECK(hybrid::parse_plan(g, "", 1) == hybrid::plan{{{}}});
    CHECK(hybrid::canonical(g, hybrid::plan{{{}}}).empty());
    // Spaces around names are not part of them; the ids of a step are sorted.
    CHECK(hybrid::parse_plan(g, " toggle(0)   move(R) ; jump(1)") ==
          hybrid::parse_plan(g, "move(R) toggle(0);jump(1)"));
    CHECK_THROWS_WITH(hybrid::parse_plan(g, "toggle(0);fly(3) toggle(1)"),
                      "plan step 1: no action 'fly(3)' in the problem");
    CHECK_THROWS_WITH(hybrid::parse_plan(g, "toggle(0) toggle(0)"), "plan step 0: action 'toggle(0)' is listed twice");
    CHECK_THROWS_WITH(hybrid::parse_plan(g, "toggle(0);toggle(1)", 3), "plan: 2 steps, the makespan is 3");
    CHECK_THROWS_AS(hybrid::parse_plan(g, "move(r)"), hybrid::input_error); // names are case-sensitive
}

TEST_CASE("explain_plan: the history state by state, with the validator's verdict") {
    toy::instance in{.cells = 2, .max_on = 2, .forbidden = 1};
    auto g = hybrid::model::lower<toy::domain>(in);
    for (std::string text : {"toggle(0) move(R);toggle(1)", "move(R);toggle(1) move(L);toggle(0)", "toggle(0)",
                             "toggle(0);toggle(1)", "toggle(0) move(R);;toggle(1)", "toggle(0) jump(1);toggle(1)"}) {
        CAPTURE(text);
        auto p = hybrid::parse_plan(g, text);
        std::ostringstream out;
        CHECK(hybrid::model::explain_plan<toy::domain>(out, in, g, p) == validate<toy::domain>(in, g, p));
        CHECK_THAT(out.str(), Catch::StartsWith("S0: at()=0\n  check power (object 0): !on(0) !on(1) -> passes\n"));
    }
    std::ostringstream out;
    CHECK(hybrid::model::explain_plan<toy::domain>(out, in, g, hybrid::parse_plan(g, "toggle(0) move(R);toggle(1)")) ==
          "S1: check glare (object 0) fails");
    CHECK(out.str() == "S0: at()=0\n"
                       "  check power (object 0): !on(0) !on(1) -> passes\n"
                       "  check glare (object 0): does not apply\n"
                       "  check glare (object 1): does not apply\n"
                       "step 0: move(R) toggle(0)\n"
                       "S1: on(0) at()=1\n"
                       "  check power (object 0): on(0) !on(1) -> passes\n"
                       "  check glare (object 0): at()=1 -> FAILS\n"
                       "  check glare (object 1): does not apply\n"
                       "step 1: toggle(1)\n"
                       "S2: on(0) on(1) at()=1\n"
                       "  check power (object 0): on(0) on(1) -> passes\n"
                       "  check glare (object 0): at()=1 -> FAILS\n"
                       "  check glare (object 1): at()=1 -> passes\n"
                       "goal: holds in S2\n"
                       "infeasible: S1: check glare (object 0) fails\n");
    std::ostringstream bad;
    CHECK(hybrid::model::explain_plan<toy::domain>(bad, in, g, hybrid::plan{{{0}, {999999}}}) ==
          validate<toy::domain>(in, g, hybrid::plan{{{0}, {999999}}}));
    CHECK_THAT(bad.str(), Catch::Contains("step 1: (action id 999999 does not exist"));
}

} // namespace validate_test
