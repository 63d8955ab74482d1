// model/validate.hpp: the independent validator accepts feasible plans and
// rejects wrong ones with a reason.
#include <catch2/catch.hpp>

#include "support/plan_text.hpp"
#include "support/toy_domain.hpp"
#include "tutorial/fetch.hpp"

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
    CHECK(check(in, "toggle(0) move(R); ;toggle(1)") == "step 1: the step has no action");
    CHECK(check(in, "toggle(0) jump(1);toggle(1)") == "step 0: jump(1) is never applicable");
}

TEST_CASE("validate: a failing check is named with its state and object") {
    toy::instance tight{.cells = 2, .max_on = 1};
    CHECK(check(tight, "toggle(0) move(R);toggle(1)") == "S2: check power (object 0) fails");
    CHECK_FALSE(check(tight, "toggle(0) move(R);toggle(1)", false));  // a candidate all the same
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
